// `conepen bench --checkpoint DIR`: the steps of a saved push, from its checkpoint, in
// alternating segments with the dormant grains (dem/dormant.hpp) skipped and visited. Skipping
// them changes no bit, so the segments continue one trajectory, and each pair of neighbouring
// segments compares the two ways on nearly the same state (paired, as bench's thread speed-up).
// The segments step as a push does: sleep checks every 100 steps, and the one step before each
// that closes its kick (continue_penetration). A benchmark prints figures; it asserts nothing.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "dem/integrator.hpp"
#include "dem/scene_setup.hpp"
#include "dem/sleep.hpp"
#include "io/checkpoint_file.hpp"
#include "study/bench.hpp"

namespace conepen::study {

namespace {

constexpr int kCheckEvery = 100;  // steps between sleep checks, as in continue_penetration

struct Segment {
    double wall_s = 0;
    std::int64_t asleep = 0, dormant = 0;  // at the segment's last sleep check and marking
    dem::PhaseSeconds phases;              // thread 0's
    std::int64_t builds = 0;               // list builds in the segment
};

// `checks` sleep checks' worth of steps, as the push takes them.
Segment run_segment(dem::System& s, int checks) {
    Segment seg;
    for (dem::ThreadScratch& t : s.scratch) t.phases = {};
    const std::int64_t builds = s.neighbors.builds;
    const auto t0 = std::chrono::steady_clock::now();
    for (int c = 0; c < checks; ++c) {
        dem::advance(s, kCheckEvery - 1);
        seg.dormant = s.dormant.marked;
        dem::advance(s, 1);
        if (s.sleep.enabled) seg.asleep = dem::fall_asleep(s, kCheckEvery * s.dt);
    }
    seg.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seg.builds = s.neighbors.builds - builds;
    if (!s.scratch.empty()) seg.phases = s.scratch.front().phases;
    return seg;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int bench_checkpoint(const std::string& dir, int steps, const RunOptions& g) {
    const Checkpoint head = read_checkpoint_header(dir);
    if (head.phase != "penetration")
        throw InputError({dir, 0, "--checkpoint"}, head.phase,
                         "bench --checkpoint steps a push, and this checkpoint is of its " +
                             head.phase + " phase",
                         "the checkpoint of a run in its penetration phase");
    const Scene sc = load_scene_string(head.scene_toml, dir + "/state.h5");
    const int threads = g.threads > 0 ? g.threads : head.threads;
    dem::System s = dem::system_for_scene(sc, threads);
    const Checkpoint ck = load_checkpoint_state(dir, s);  // the frames are not needed
    const int per_segment = 2;                            // sleep checks per segment
    const int segments = std::max(2, (steps > 0 ? steps : 2000) / (per_segment * kCheckEvery));
    const std::size_t n = s.particles.size();
    fmt::print(
        "conepen bench --checkpoint: {} grains at push step {} of {}, {} thread(s), {} segments "
        "of {} steps, the dormant grains skipped and visited in turn{}\n",
        n, ck.penetration.steps_done, ck.penetration.total_steps, dem::worker_threads(s), segments,
        per_segment * kCheckEvery,
        s.sleep.enabled ? "" : " (sleeping is off in this run: nothing is dormant)");
    std::vector<double> ratios;
    double skipping_s = 0, visiting_s = 0;
    Segment last_skipping;
    double previous = 0;  // the last segment's wall time
    for (int k = 0; k < segments; ++k) {
        const bool skip = k % 2 == 0;
        s.dormant.enabled = skip;
        const Segment seg = run_segment(s, per_segment);
        (skip ? skipping_s : visiting_s) += seg.wall_s;
        if (skip) last_skipping = seg;
        // Each visiting segment against the skipping one before it.
        if (!skip) ratios.push_back(seg.wall_s / previous);
        previous = seg.wall_s;
        const double per = seg.wall_s / (static_cast<double>(n) * per_segment * kCheckEvery);
        // Thread 0's phases in ms per step, over the steps without a list build; what they
        // leave of the wall time is the builds, the markings, the sleep checks.
        const dem::PhaseSeconds& ph = seg.phases;
        const double ms = 1e3 / static_cast<double>(std::max<std::int64_t>(1, ph.steps));
        const double in_phases = ph.drift + ph.drift_wait + ph.forces + ph.forces_wait + ph.finish;
        fmt::print(
            "  segment {:>2} ({}): {:.2f} s, {:.3e} s per particle-step; {:.1f} % asleep{}; "
            "thread 0 per step (ms): drift {:.2f}, forces {:.2f}, waits {:.2f}, finish {:.2f}; "
            "outside the phases {:.2f} s ({} list builds)\n",
            k + 1, skip ? "dormant skipped" : "every grain visited", seg.wall_s, per,
            100.0 * seg.asleep / n,
            skip ? fmt::format(", {:.1f} % dormant", 100.0 * seg.dormant / n) : "", ms * ph.drift,
            ms * ph.forces, ms * (ph.drift_wait + ph.forces_wait), ms * ph.finish,
            seg.wall_s - in_phases, seg.builds);
        std::fflush(stdout);
    }
    fmt::print(
        "  skipping the dormant grains: {:.2f}x faster (median of {} paired segments; totals "
        "{:.1f} s against {:.1f} s); {:.1f} % of the grains asleep and {:.1f} % dormant at the "
        "last skipping segment\n",
        median(ratios), ratios.size(), skipping_s, visiting_s, 100.0 * last_skipping.asleep / n,
        100.0 * last_skipping.dormant / n);
    return 0;
}

}  // namespace conepen::study
