// The engine's state file is complete: a System whose every carried field holds a value of
// its own is written, read back into a fresh System and compared field by field, bit for bit.
// And the fields of the engine's structs are listed here, each with how the state file treats
// it (written; from the scene, which rebuilds it; scratch, recomputed every step): a field
// added to the engine changes its struct's size, and the static_asserts below fail until the
// new field is written in io/engine_state.cpp (or said here to come from the scene) and listed.
#include "io/engine_state.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "dem/system.hpp"
#include "io/h5.hpp"

namespace conepen {
namespace {

using dem::ContactHistory;
using dem::Vec3;
template <class T>
using Vec = std::vector<T>;

// Mirrors of the engine's structs, member for member in the same order.
struct ParticlesFields {
    Vec<std::int32_t> id;                                // written
    Vec<double> radius, inv_mass, inv_inertia;           // written
    Vec<Vec3> position, velocity, omega, force, torque;  // written
    Vec<ContactHistory> floor_history, cone_history;     // written
    Vec<std::uint8_t> wall_touching;                     // derived from the histories on read
    Vec<std::uint8_t> sleep_state, quiet_checks;         // written
    Vec<Vec3> sleep_anchor;                              // written
    Vec<Vec3> kept_force, kept_torque;                   // written
};
struct NeighborListFields {
    double skin, cutoff;                                      // written
    Vec<std::int32_t> offset, partner, partner_id, owner_id;  // written
    Vec<ContactHistory> history_by_slot;                      // written, in entry order
    Vec<std::int32_t> slot;                                   // identity on read
    Vec<std::uint8_t> maybe_active;                           // derived from history on read
    Vec<Vec3> reference_position;                             // written
    Vec<std::int32_t> partner_offset, partner_entry;          // derived from partner
    std::int64_t builds;                                      // written
};
struct BoxFields {
    double lx, ly;                       // scene
    bool periodic_x, periodic_y, floor;  // scene
    double z_max;                        // written
};
struct ConeFields {
    ConeGeometry shape;     // scene
    double axis_x, axis_y;  // scene
    double tip_z;           // written
    Vec3 velocity;          // scene
    bool active;            // written
};
struct ObservablesFields {
    Vec3 cone_force, floor_force;  // written
    std::int64_t contact_count;    // written
    double max_overlap_ratio;      // written
};
struct SystemFields {
    dem::Particles particles;         // see ParticlesFields
    dem::Box box;                     // see BoxFields
    dem::Cone cone;                   // see ConeFields
    dem::NeighborList neighbors;      // see NeighborListFields
    dem::Materials materials;         // scene
    Vec3 gravity;                     // scene (constant)
    double dt, time;                  // written
    std::int64_t step;                // written
    int threads, sort_every_builds;   // run options
    double max_overlap_ratio;         // scene
    dem::SleepSettings sleep;         // scene
    dem::DormantGrains dormant;       // inside advance() only (dem/dormant.hpp)
    dem::StepObservables last;        // see ObservablesFields
    Vec<Vec3> frozen_load;            // written
    Vec<std::uint8_t> frozen_rebase;  // written
    Vec<dem::ThreadScratch> scratch;  // scratch
    Vec<std::size_t> block_start;     // written
};

#define CONEPEN_ADDED_FIELD(what)                                                           \
    what ": a field was added to the engine: write and read it in io/engine_state.cpp (or " \
         "note that the scene rebuilds it) and list it in tests/io/engine_state_test.cpp"
static_assert(sizeof(dem::Particles) == sizeof(ParticlesFields), CONEPEN_ADDED_FIELD("Particles"));
static_assert(sizeof(dem::NeighborList) == sizeof(NeighborListFields),
              CONEPEN_ADDED_FIELD("NeighborList"));
static_assert(sizeof(dem::Box) == sizeof(BoxFields), CONEPEN_ADDED_FIELD("Box"));
static_assert(sizeof(dem::Cone) == sizeof(ConeFields), CONEPEN_ADDED_FIELD("Cone"));
static_assert(sizeof(dem::StepObservables) == sizeof(ObservablesFields),
              CONEPEN_ADDED_FIELD("StepObservables"));
static_assert(sizeof(dem::System) == sizeof(SystemFields), CONEPEN_ADDED_FIELD("System"));

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every written field with a value of its own (k: a counter that makes each one distinct).
dem::System distinctive_system() {
    dem::System s;
    double k = 1.0;
    auto next = [&k] { return k += 0.125; };
    auto vec3 = [&] { return Vec3{next(), next(), next()}; };
    auto history = [&] { return ContactHistory{vec3(), vec3(), next()}; };
    dem::Particles& p = s.particles;
    for (int i = 0; i < 3; ++i) {
        p.add(1e-3 * next(), 2500.0, vec3(), vec3());
        p.omega[i] = vec3();
        p.force[i] = vec3();
        p.torque[i] = vec3();
        p.floor_history[i] = history();
        p.cone_history[i] = history();
        p.id[i] = 10 + i;
    }
    p.sleep_state = {0, 1, 3};
    p.quiet_checks = {2, 0, 1};
    p.sleep_anchor = {vec3(), vec3(), vec3()};
    p.kept_force = {vec3(), vec3(), vec3()};
    p.kept_torque = {vec3(), vec3(), vec3()};
    dem::NeighborList& nl = s.neighbors;
    nl.skin = next();
    nl.cutoff = next();
    nl.offset = {0, 2, 3, 3};
    nl.partner = {1, 2, 2};
    nl.partner_id = {11, 12, 12};
    nl.owner_id = {10, 10, 11};
    // Stored by slot in another order than the entries' (as a list build leaves them).
    nl.history_by_slot = {history(), history(), ContactHistory{}};
    nl.slot = {0, 2, 1};
    nl.refresh_maybe_active();
    nl.reference_position = {vec3(), vec3(), vec3()};
    nl.builds = 17;
    s.box.z_max = next();
    s.cone.tip_z = next();
    s.cone.active = true;
    s.dt = next();
    s.time = next();
    s.step = 4242;
    s.last = {vec3(), vec3(), 99, next()};
    s.frozen_load = {vec3(), vec3(), vec3()};
    s.frozen_rebase = {0, 1, 0};
    s.block_start = {0, 3};
    return s;
}

TEST(EngineState, EveryCarriedFieldRoundTripsBitForBit) {
    const dem::System a = distinctive_system();
    h5::MemoryFile f;
    write_state(h5::create_group(f.get(), "state").get(), a, /*compress=*/true);
    dem::System b;  // as system_for_scene leaves it: nothing of the state
    read_state(h5::open_group(f.get(), "state").get(), b);

    const dem::Particles &p = a.particles, &q = b.particles;
    EXPECT_TRUE(same_bits(p.id, q.id));
    EXPECT_TRUE(same_bits(p.radius, q.radius));
    EXPECT_TRUE(same_bits(p.inv_mass, q.inv_mass));
    EXPECT_TRUE(same_bits(p.inv_inertia, q.inv_inertia));
    EXPECT_TRUE(same_bits(p.position, q.position));
    EXPECT_TRUE(same_bits(p.velocity, q.velocity));
    EXPECT_TRUE(same_bits(p.omega, q.omega));
    EXPECT_TRUE(same_bits(p.force, q.force));
    EXPECT_TRUE(same_bits(p.torque, q.torque));
    EXPECT_TRUE(same_bits(p.floor_history, q.floor_history));
    EXPECT_TRUE(same_bits(p.cone_history, q.cone_history));
    EXPECT_TRUE(same_bits(p.sleep_state, q.sleep_state));
    EXPECT_TRUE(same_bits(p.quiet_checks, q.quiet_checks));
    EXPECT_TRUE(same_bits(p.sleep_anchor, q.sleep_anchor));
    EXPECT_TRUE(same_bits(p.kept_force, q.kept_force));
    EXPECT_TRUE(same_bits(p.kept_torque, q.kept_torque));
    EXPECT_EQ(q.wall_touching.size(), q.size());  // derived again on read
    for (std::size_t i = 0; i < q.size(); ++i)
        EXPECT_EQ(q.wall_touching[i] != 0,
                  p.floor_history[i].active() || p.cone_history[i].active());
    const dem::NeighborList &m = a.neighbors, &n = b.neighbors;
    EXPECT_TRUE(same_bits(m.skin, n.skin));
    EXPECT_TRUE(same_bits(m.cutoff, n.cutoff));
    EXPECT_TRUE(same_bits(m.offset, n.offset));
    EXPECT_TRUE(same_bits(m.partner, n.partner));
    EXPECT_TRUE(same_bits(m.partner_id, n.partner_id));
    EXPECT_TRUE(same_bits(m.owner_id, n.owner_id));
    EXPECT_TRUE(same_bits(m.histories_in_entry_order(), n.histories_in_entry_order()));
    // Entry 1 (slot 2) is the one without a spring, before and after: the file is in entry
    // order whatever the slots.
    EXPECT_FALSE(m.history_of(1).active());
    EXPECT_FALSE(n.history_of(1).active());
    EXPECT_TRUE(n.history_of(2).active());
    EXPECT_TRUE(same_bits(m.maybe_active, n.maybe_active));  // derived again on read
    EXPECT_TRUE(same_bits(m.reference_position, n.reference_position));
    EXPECT_EQ(m.builds, n.builds);
    EXPECT_TRUE(same_bits(a.box.z_max, b.box.z_max));
    EXPECT_TRUE(same_bits(a.cone.tip_z, b.cone.tip_z));
    EXPECT_EQ(a.cone.active, b.cone.active);
    EXPECT_TRUE(same_bits(a.dt, b.dt));
    EXPECT_TRUE(same_bits(a.time, b.time));
    EXPECT_EQ(a.step, b.step);
    EXPECT_TRUE(same_bits(std::vector<Vec3>{a.last.cone_force, a.last.floor_force},
                          std::vector<Vec3>{b.last.cone_force, b.last.floor_force}));
    EXPECT_EQ(a.last.contact_count, b.last.contact_count);
    EXPECT_TRUE(same_bits(a.last.max_overlap_ratio, b.last.max_overlap_ratio));
    EXPECT_TRUE(same_bits(a.frozen_load, b.frozen_load));
    EXPECT_TRUE(same_bits(a.frozen_rebase, b.frozen_rebase));
    EXPECT_TRUE(same_bits(a.block_start, b.block_start));
}

}  // namespace
}  // namespace conepen
