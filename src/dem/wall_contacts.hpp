// One grain's contacts with the floor and the cone: at most one of each kind per grain, each
// evaluated by the same law as a pair (dem/contact/contact_kernel.hpp) against a body of
// infinite radius and mass moving at the wall's prescribed velocity (the floor at rest, the cone
// at Cone::velocity). Each kind runs the rolling law only if its own row of the material table
// has chi > 0. The wall's part of the tally (its force, the contacts, the worst overlap, a grain
// inside the cone or a frozen grain under it) goes to the caller's ForceTally.
//
// A grain's walls write only that grain's force, torque, wall histories and wall_touching flags,
// so any partition of the grains among threads evaluates them without conflicts. The drift
// (integrator.cpp) evaluates them right after it has moved the grain, while the grain is in the
// cache: a force pass then starts from each grain's weight plus its walls, and adds the pairs.
#pragma once

#include <cmath>
#include <cstddef>

#include "dem/cone.hpp"
#include "dem/contact/contact_kernel.hpp"
#include "dem/contact/epsd3_rolling.hpp"
#include "dem/sleep.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

// Keeps in w the larger overlap ratio of w's and (ratio, a, b): the contact of grain a with
// grain b (-1: the floor, -2: the cone).
inline void keep_worst(OverlapRecord& w, double ratio, std::int32_t a, std::int32_t b) {
    if (ratio > w.ratio) w = {ratio, a, b};
}

// epsd3's rolling inertia of grain i on a wall [kg m^2].
inline double wall_inertia(const Particles& p, std::size_t i) {
    return epsd3_wall_inertia(p.radius[i] * p.radius[i] / p.inv_mass[i]);
}

// The geometry of grain i against a wall: the normal from the wall to the grain, the overlap.
inline ContactGeometry wall_geometry(const Particles& p, std::size_t i, const Vec3& normal,
                                     double overlap) {
    const double r = p.radius[i];
    return {normal, overlap, r, 0.0, r, std::sqrt(1.0 / p.inv_mass[i]), wall_inertia(p, i)};
}

// Adds a wall contact's result to grain i and to the tally: the force and torque on the grain,
// the reaction on the wall (wall_force), the count, the worst overlap (wall: -1 the floor, -2 the
// cone) and the grain's touching flag.
inline void add_wall_result(Particles& p, std::size_t i, const ContactResult& c, double overlap,
                            Vec3& wall_force, ForceTally& tally, std::int32_t wall,
                            std::uint8_t flag) {
    p.force[i] += c.force_i;
    p.torque[i] += c.torque_i;
    wall_force -= c.force_i;
    ++tally.contacts;
    keep_worst(tally.worst, overlap / p.radius[i], p.id[i], wall);
    p.wall_touching[i] |= flag;
}

// Adds grain i's floor and cone contacts to its force and torque, advancing their springs by dt
// (0: the present state's forces without the step's motion). A sleeping grain's floor contact
// is evaluated at rest, on a copy of its spring. A frozen grain (held still) needs no floor
// contact; the cone must not reach it (the zone was too small), which is reported like a grain
// inside the cone, as the run's failure.
inline void add_wall_contacts(System& s, const ConeShapeCache& shape, std::size_t i,
                              ForceTally& tally, double dt) {
    Particles& p = s.particles;
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    const Vec3 zero{};
    if (p.frozen(i)) {
        if (s.cone.active && cone_contact(s.cone, shape, s.box, x, r).touching)
            tally.frozen_hit_id = p.id[i];
        return;
    }
    std::uint8_t& touching = p.wall_touching[i];
    if (s.box.floor) {
        if (x.z < r) {
            const bool at_rest = p.sleeping_on() && p.sleep_state[i] == kAsleep;
            ContactHistory frozen;
            ContactHistory& h = at_rest ? (frozen = p.floor_history[i]) : p.floor_history[i];
            const ContactGeometry g = wall_geometry(p, i, {0, 0, 1}, r - x.z);
            const ContactMotion mo{p.velocity[i], zero, p.omega[i], zero};
            const ContactResult c =
                evaluate_contact(g, mo, s.materials.floor, h, at_rest ? 0.0 : dt);
            add_wall_result(p, i, c, g.overlap, tally.floor_force, tally, -1,
                            Particles::kFloorTouching);
        } else if (touching & Particles::kFloorTouching) {
            p.floor_history[i].reset();
            touching &= ~Particles::kFloorTouching;
        }
    }
    if (s.cone.active) {
        const ConeContact cc = cone_contact(s.cone, shape, s.box, x, r);
        if (cc.inside) {
            tally.inside_id = p.id[i];
        } else if (cc.touching) {
            const ContactGeometry g = wall_geometry(p, i, cc.normal, cc.overlap);
            const ContactMotion mo{p.velocity[i], s.cone.velocity, p.omega[i], zero};
            const ContactResult c =
                evaluate_contact(g, mo, s.materials.cone, p.cone_history[i], dt);
            add_wall_result(p, i, c, g.overlap, tally.cone_force, tally, -2,
                            Particles::kConeTouching);
        } else if (touching & Particles::kConeTouching) {
            p.cone_history[i].reset();
            touching &= ~Particles::kConeTouching;
        }
    }
}

}  // namespace conepen::dem
