#include "dem/energy_watch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dem/contact/pair_material.hpp"
#include "dem/integrator.hpp"

namespace conepen::dem {

namespace {

// The elastic energy of the normal law and of the tangential spring of one contact [J].
double contact_energy(const PairMaterial& m, double overlap, double r_eff,
                      const ContactHistory& h) {
    const double a = std::sqrt(r_eff * overlap);  // contact radius sqrt(R* delta) [m]
    return elastic_energy(m.normal, a, overlap) + spring_energy(m.tangential, a, h.shear);
}

}  // namespace

MechanicalEnergy mechanical_energy(const System& s) {
    MechanicalEnergy e;
    const Particles& p = s.particles;
    const NeighborList& nl = s.neighbors;
    e.kinetic = kinetic_energy(s);
    const bool listed = nl.offset.size() == p.size() + 1;
    const ConeShapeCache shape(s.cone);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        const double r = p.radius[i];
        if (!p.frozen(i)) e.gravitational -= p.mass(i) * dot(s.gravity, x);
        if (listed) {
            for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
                const int j = nl.partner[k];
                const double rsum = r + p.radius[j];
                const double d2 = norm2(s.box.delta(x, p.position[j]));
                if (d2 >= rsum * rsum) continue;
                const double r_eff = r * p.radius[j] / rsum;
                e.elastic += contact_energy(s.materials.grain, rsum - std::sqrt(d2), r_eff,
                                            nl.history_of(static_cast<std::size_t>(k)));
            }
        }
        if (s.box.floor && x.z < r)
            e.elastic += contact_energy(s.materials.floor, r - x.z, r, p.floor_history[i]);
        if (s.cone.active) {
            const ConeContact c = cone_contact(s.cone, shape, s.box, x, r);
            if (c.touching && !c.inside)
                e.elastic += contact_energy(s.materials.cone, c.overlap, r, p.cone_history[i]);
        }
    }
    return e;
}

double EnergyWatch::cone_power(const System& s) const {
    return s.cone.active ? -dot(s.last.cone_force, s.cone.velocity) : 0.0;
}

void EnergyWatch::start(const System& s) {
    last_ = mechanical_energy(s);
    work_ = 0;
    power_ = cone_power(s);
    double weight_radius = 0;  // sum m |g| r [J]
    const double g = norm(s.gravity);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (!s.particles.frozen(i))
            weight_radius += s.particles.mass(i) * g * s.particles.radius[i];
    floor_ = settings_.absolute_floor * weight_radius;
    last_step_ = s.step;
    started_ = true;
}

void EnergyWatch::after_step(const System& s) {
    if (settings_.check_every <= 0) return;
    if (!started_) start(s);
    accumulate_work(s);
    if (s.step % settings_.check_every == 0) check(s);
}

void EnergyWatch::accumulate_work(const System& s) noexcept {
    if (settings_.check_every <= 0) return;
    const double power = cone_power(s);
    work_ += 0.5 * (power_ + power) * s.dt;
    power_ = power;
}

std::int64_t EnergyWatch::steps_to_check(const System& s) const {
    if (settings_.check_every <= 0) return 0;
    return settings_.check_every - s.step % settings_.check_every;  // s.step >= 0
}

void EnergyWatch::check(const System& s) {
    if (!started_) start(s);
    const MechanicalEnergy now = mechanical_energy(s);
    const double growth = (now.total() - last_.total()) - work_;
    const double scale = last_.kinetic + last_.elastic + std::abs(work_);
    const double allowed = settings_.relative_tolerance * scale + floor_;
    ++checks_;
    worst_ratio_ = std::max(worst_ratio_, growth / allowed);
    if (scale > 0) worst_relative_ = std::max(worst_relative_, growth / scale);
    if (!(growth <= allowed))  // also catches NaN
        throw RuntimeFailure(fmt::format(
            "unstable at step {} (t = {:.6g} s): mechanical energy grew by {:.4g} J beyond the "
            "cone's work in the last {} steps (allowed {:.4g} J); now kinetic {:.4g} J, "
            "gravitational {:.4g} J, elastic {:.4g} J, cone work {:.4g} J; reduce dt",
            s.step, s.time, growth, s.step - last_step_, allowed, now.kinetic, now.gravitational,
            now.elastic, work_));
    last_ = now;
    last_step_ = s.step;
    work_ = 0;
}

}  // namespace conepen::dem
