// Everything the engine integrates, as plain data: grains, box, cone, neighbour list,
// materials and the clock. Free functions in forces.hpp and integrator.hpp act on it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "dem/box.hpp"
#include "dem/cone.hpp"
#include "dem/contact/pair_material.hpp"
#include "dem/contact_lanes.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

struct Materials {
    PairMaterial grain;     // grain-grain
    PairMaterial floor;     // grain-floor (the grains' own material, as in the paper)
    PairMaterial cone;      // grain-cone (mu_og; the grains' E and nu)
    double density = 2500;  // [kg/m^3]
};

// Observables of the last force evaluation.
struct StepObservables {
    Vec3 cone_force;                 // force of the grains on the cone [N]; +z resists the push
    Vec3 floor_force;                // force of the grains on the floor [N]
    std::int64_t contact_count = 0;  // grain-grain + floor + cone contacts
    double max_overlap_ratio = 0;    // max delta / r_min over contacts [-]
};

// The worst overlap seen by one thread: ratio delta / min(r_i, r_j) and the two grain ids
// (id_j = -1: the floor, -2: the cone).
struct OverlapRecord {
    double ratio = 0;
    std::int32_t id_i = -1, id_j = -1;
};

// What one thread of the force pass found, combined in thread order afterwards.
struct ForceTally {
    Vec3 cone_force, floor_force;  // [N]
    std::int64_t contacts = 0;
    OverlapRecord worst;
    std::int32_t inside_id = -1;      // a grain whose centre is inside the cone, or -1
    std::int32_t frozen_hit_id = -1;  // a frozen grain the cone touches, or -1
};

// A force and torque that a thread adds to a grain of another thread's block: a pair across
// the block boundary. Applied after the pair loops, in thread order, by the thread whose drift
// range holds the grain (drift_range).
struct CrossContribution {
    std::int32_t index;  // grain index
    Vec3 force;          // [N]
    Vec3 torque;         // [N m]
};

// A listed pair that the force pass's screening found touching, with what the screening
// already computed (forces.cpp).
struct TouchingPair {
    std::int32_t slot;  // the list entry's history slot (NeighborList::history_by_slot)
    std::int32_t i;     // owner grain
    std::int32_t j;     // partner grain
    Vec3 d;             // x_i - x_j, minimum image [m]
    double d2;          // |d|^2 [m^2]
};

// Wall time a thread spent in each phase of the steps advance() ran (dem/integrator.cpp; a step
// that rebuilds the list counts its drift, not its rebuild and force pass, nor as a step) [s].
// `conepen bench
// --phases` prints them: the waits show the imbalance of the blocks, and what the phases of
// all threads leave of the wall time is the part outside them (list builds, the serial loop).
struct PhaseSeconds {
    double drift = 0;        // half kick, drift, checks, floor and cone of the thread's range
    double drift_wait = 0;   // at the barrier after the drift
    double forces = 0;       // the block's own pair sums
    double forces_wait = 0;  // at the barrier after them
    double finish = 0;       // other blocks' contributions, the closing half kick, the hook,
                             // and the wait at the next step's start for thread 0's hook
    std::int64_t steps = 0;
};

struct alignas(64) ThreadScratch {
    std::vector<CrossContribution> cross;  // this thread's contributions to other blocks
    // Corrections to sleeping grains' kept loads from the grains this thread woke at the last
    // step's end (dem/sleep.hpp), applied behind the next barrier.
    std::vector<CrossContribution> wake_corrections;
    // Dormant grains with a listed partner this thread woke at the step's end (dem/dormant.hpp),
    // no longer dormant from the next step on.
    std::vector<std::int32_t> roused;
    std::vector<TouchingPair> touching;  // the force pass's screened pairs, one chunk
    ContactLanes lanes;                  // the same pairs in SIMD lanes
    ForceTally tally;
    double moved2 = 0;      // largest squared displacement since the list build [m^2]
    std::int64_t bad = -1;  // lowest index of a grain with a bad state after the drift
    PhaseSeconds phases;
};

// Sleeping grains (dem/sleep.hpp; scene keys numerics.sleep, sleep_speed, sleep_load).
struct SleepSettings {
    bool enabled = false;
    double speed = 0;   // v_s [m/s]
    double load = 1.0;  // L: wake beyond L m g, sleep below L m g / 2 [-]
};

// Dormant grains (dem/dormant.hpp): marks that live only inside one advance() call.
struct DormantGrains {
    bool enabled = true;             // skip the dormant grains while sleeping is on
    std::vector<std::uint8_t> flag;  // per grain, 1 where dormant; empty: no marks
    std::int64_t horizon_step = 0;   // the cone cannot reach a marked grain through this step
    std::int64_t marked = 0;         // grains marked dormant by the last marking
    std::int64_t markings = 0;       // markings so far
};

struct System {
    Particles particles;
    Box box;
    Cone cone;
    NeighborList neighbors;
    Materials materials;
    Vec3 gravity{0, 0, -kGravity};  // [m/s^2]
    double dt = 1e-5;               // [s]
    double time = 0;                // [s]
    std::int64_t step = 0;
    int threads = 1;                  // requested; see worker_threads()
    int sort_every_builds = 10;       // re-sort grains by cell every this many list builds
    double max_overlap_ratio = 0.05;  // delta / min(r_i, r_j) beyond this stops the run
    SleepSettings sleep;
    DormantGrains dormant;
    StepObservables last;

    // Far-field freezing (dem/far_field.hpp), by grain id: the load the active neighbours put on
    // each frozen grain when it was frozen (or last re-based) [N], and a flag for frozen grains
    // whose load must be re-based because a neighbour was released. Empty without freezing.
    std::vector<Vec3> frozen_load;
    std::vector<std::uint8_t> frozen_rebase;

    // Per-thread scratch of the force pass and the drift (sized on demand, kept between steps
    // so that a step allocates nothing).
    std::vector<ThreadScratch> scratch;
    // First grain of each thread's block, plus N at the end (balance_blocks); empty: equal split.
    std::vector<std::size_t> block_start;
};

// Threads actually used: the requested count, but at most one per kMinGrainsPerThread grains,
// since a parallel region costs more than it saves on a few hundred grains. Deterministic in
// (threads, N), so runs stay bitwise reproducible for a fixed thread count.
inline constexpr std::size_t kMinGrainsPerThread = 1000;
inline int worker_threads(const System& s) {
    const auto cap = std::max<std::size_t>(1, s.particles.size() / kMinGrainsPerThread);
    return static_cast<int>(std::min<std::size_t>(std::max(1, s.threads), cap));
}

// The grains of thread t of nt when nothing better is known: the contiguous block
// [block_begin(n, t, nt), block_begin(n, t + 1, nt)) of equal grain counts.
inline std::size_t block_begin(std::size_t n, int t, int nt) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
}

// The grains of thread t of nt: the contiguous block [first, last) of System::block_start,
// which each list build balances by work (balance_blocks), or the equal split while it is
// absent or sized for another team. The grains are sorted by cell, so a block is a compact
// region of the bed and only the pairs across its boundary touch another thread's grains.
struct BlockRange {
    std::size_t first, last;
};
inline BlockRange thread_block(const System& s, int t, int nt) {
    const std::size_t n = s.particles.size();
    const auto& b = s.block_start;
    if (b.size() == static_cast<std::size_t>(nt) + 1 && b.back() == n)
        return {b[static_cast<std::size_t>(t)], b[static_cast<std::size_t>(t) + 1]};
    return {block_begin(n, t, nt), block_begin(n, t + 1, nt)};
}

// The grains that thread t of nt kicks and drifts, and whose force sums it completes with the
// other threads' cross contributions: equal counts, whatever the force blocks. The drift costs
// the same for every grain, while the force blocks are cut to balance the pairs and contacts,
// which crowd at the bottom of a bed; with one cut for both, balancing one phase unbalanced
// the other. A grain's sums are the same either way: its own block's pairs first, then the
// cross contributions in thread order.
inline BlockRange drift_range(const System& s, int t, int nt) {
    const std::size_t n = s.particles.size();
    return {block_begin(n, t, nt), block_begin(n, t + 1, nt)};
}

// Splits the grains into worker_threads(s) contiguous blocks of equal estimated work: a
// constant per grain, its listed pairs, and its contacts at the build. The contacts change
// after the build, so state files keep the blocks (a resumed run must not recompute them).
// Called after each list build; ensure_blocks redoes it when the thread count or the grains
// changed since.
void balance_blocks(System& s);
void ensure_blocks(System& s);

// Sets up the neighbour list skin/cutoff for the current grains (call after adding grains).
void prepare_neighbors(System& s, double skin);

}  // namespace conepen::dem
