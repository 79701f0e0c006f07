// `conepen bench`: engine throughput on the fixed reference scene (data/scenes/
// bench_reference.toml): particle-steps per second of the penetration phase for 1 and 2
// threads, from one settled bed, plus the memory per grain, and the 2-thread speed-up of one
// more push run in alternating 1- and 2-thread segments (paired_speedup). `--scaling`: wall
// time per particle-step at about 1e4, 1e5 and 1e6 grains on 1 and 2 threads, the fitted
// exponent of wall time against N, and the per-thread cost at the largest bed over the
// smallest. A benchmark prints figures; it asserts nothing.
//
// The large beds are the settled reference bed tiled kx x ky times in x and y: the tile is
// periodic, so the copies join without a seam and every grain has the contacts of a settled
// bed from the first step (only the tangential springs start unloaded). The cone of the
// reference scene stands at the centre of the large box and pushes at its speed.
#include "study/bench.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "core/constants.hpp"
#include "core/scene.hpp"
#include "dem/bed_tiling.hpp"
#include "dem/integrator.hpp"
#include "dem/memory_estimate.hpp"
#include "dem/scene_setup.hpp"
#include "dem/sleep.hpp"
#include "study/bed_cache.hpp"
#include "study/run_options.hpp"

namespace conepen::study {

namespace {

// Heap bytes the engine holds, divided by the grain count.
double bytes_per_grain(const dem::System& s) {
    return static_cast<double>(dem::engine_heap_bytes(s)) /
           static_cast<double>(std::max<std::size_t>(1, s.particles.size()));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// kx x ky copies of a settled periodic bed side by side (dem/bed_tiling.hpp), the cone at the
// centre of the large box.
dem::System tiled_bed(const dem::System& tile, int kx, int ky) {
    dem::System s = tile;
    s.particles = dem::tiled_particles(tile.particles, tile.box, kx, ky);
    s.neighbors = {};
    s.scratch.clear();
    s.box.lx = kx * tile.box.lx;
    s.box.ly = ky * tile.box.ly;
    s.cone.axis_x = 0.5 * s.box.lx;
    s.cone.axis_y = 0.5 * s.box.ly;
    for (dem::Vec3& f : s.particles.force) f = {};
    for (dem::Vec3& t : s.particles.torque) t = {};
    dem::prepare_neighbors(s, tile.neighbors.skin);
    return s;
}

// The lowest tip height above z_s at which the cone touches no grain (as the penetration
// protocol starts), by bisection over the grains within its footprint.
double free_tip_height(const dem::System& s, double surface_z) {
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const dem::Vec3 d =
            s.box.delta(s.particles.position[i], {s.cone.axis_x, s.cone.axis_y, 0.0});
        const double reach = s.cone.shape.radius + s.particles.radius[i];
        if (d.x * d.x + d.y * d.y < reach * reach) near.push_back(i);
    }
    auto touches = [&](double tip_z) {
        dem::Cone c = s.cone;
        c.tip_z = tip_z;
        const dem::ConeShapeCache shape(c);
        for (std::size_t i : near)
            if (dem::cone_contact(c, shape, s.box, s.particles.position[i], s.particles.radius[i])
                    .touching)
                return true;
        return false;
    };
    double lo = surface_z, hi = surface_z;
    for (std::size_t i : near) hi = std::max(hi, s.particles.position[i].z + s.particles.radius[i]);
    hi += 1e-9;
    if (!touches(lo)) return lo;
    for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
        const double mid = 0.5 * (lo + hi);
        (touches(mid) ? lo : hi) = mid;
    }
    return hi;
}

constexpr int kSleepCheck = 100;  // steps between sleep checks, as in continue_penetration

struct ScalingPoint {
    std::size_t grains = 0;
    double wall_s = 0;  // [s] for the fixed number of steps
    double bytes_per_grain = 0;
    double contacts_per_grain = 0;
};

// Least-squares slope of ln y against ln x.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < x.size(); ++k) mx += std::log(x[k]), my += std::log(y[k]);
    mx /= x.size();
    my /= y.size();
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        const double dx = std::log(x[k]) - mx;
        sxy += dx * (std::log(y[k]) - my);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

}  // namespace

int bench_scaling(const std::string& scene_path, int steps, const std::vector<double>& sizes,
                  const std::string& cache_dir, const RunOptions& g) {
    if (steps <= 0) steps = 200;
    // One thread and two, in turn at each size from the same tiled bed (the speed-up against
    // N), unless --threads names one count.
    const std::vector<int> counts =
        g.threads > 0 ? std::vector<int>{g.threads} : std::vector<int>{1, 2};
    Scene sc = load_scene(scene_path);
    dem::System tile = dem::system_for_scene(sc, counts.back());
    const dem::BedReport bed =
        prepare_or_load_bed_reporting(tile, sc, cache_dir, "bench: settling the reference bed", g);
    const std::size_t n0 = tile.particles.size();
    fmt::print(
        "conepen bench --scaling: tiles of the reference bed ({} grains, {:.0f} x {:.0f} "
        "mm), {} steps of the cone push each, {} thread(s)\n",
        n0, 1e3 * tile.box.lx, 1e3 * tile.box.ly, steps,
        counts.size() == 1 ? std::to_string(counts.front()) : "1 and 2");
    std::vector<std::vector<ScalingPoint>> points(counts.size());
    for (double target : sizes) {
        const double tiles = std::max(1.0, target / n0);
        const int kx = std::max(1, static_cast<int>(std::lround(std::sqrt(tiles))));
        const int ky = std::max(1, static_cast<int>(std::lround(tiles / kx)));
        dem::System start = tiled_bed(tile, kx, ky);
        start.cone.tip_z = free_tip_height(start, bed.surface_z);
        start.cone.active = true;
        for (std::size_t c = 0; c < counts.size(); ++c) {
            dem::System s = start;
            s.threads = counts[c];
            dem::initialize(s);
            const auto t0 = std::chrono::steady_clock::now();
            // With sleeping grains (numerics.sleep), the push's sleep checks as
            // continue_penetration makes them.
            std::int64_t asleep = 0;
            for (int done = 0; done < steps;) {
                const int n = s.sleep.enabled ? std::min(steps - done, kSleepCheck) : steps;
                dem::advance(s, n);
                done += n;
                if (s.sleep.enabled) asleep = dem::fall_asleep(s, n * s.dt);
            }
            ScalingPoint pt;
            pt.wall_s = seconds_since(t0);
            pt.grains = s.particles.size();
            pt.bytes_per_grain = bytes_per_grain(s);
            pt.contacts_per_grain = static_cast<double>(s.last.contact_count) / pt.grains;
            points[c].push_back(pt);
            const std::string speedup =
                c > 0 ? fmt::format(", speed-up {:.2f}x", points[0].back().wall_s / pt.wall_s) : "";
            // Thread 0's phases per particle-step of the steps without a list build, and the
            // builds: what grows with N shows here.
            const dem::PhaseSeconds& ph = s.scratch.front().phases;
            const double per =
                1e9 / (static_cast<double>(pt.grains) * std::max<std::int64_t>(1, ph.steps));
            fmt::print(
                "  N = {:>8} ({:>2} x {:>2} tiles, {:.0f} x {:.0f} mm), {} thread(s): "
                "{:.2f} s, {:.3e} s per particle-step ({:.3e} particle-steps/s{}), {:.0f} "
                "bytes/grain, {:.2f} contacts/grain; {} list builds; thread 0 per particle-step "
                "(ns): drift {:.1f}, forces {:.1f}, waits {:.1f}, rest {:.1f}\n",
                pt.grains, kx, ky, 1e3 * s.box.lx, 1e3 * s.box.ly, counts[c], pt.wall_s,
                pt.wall_s / (static_cast<double>(pt.grains) * steps),
                static_cast<double>(pt.grains) * steps / pt.wall_s, speedup, pt.bytes_per_grain,
                pt.contacts_per_grain, s.neighbors.builds, per * ph.drift, per * ph.forces,
                per * (ph.drift_wait + ph.forces_wait), per * ph.finish);
            if (s.sleep.enabled)
                fmt::print("    sleeping grains: {} of {} asleep at the end\n", asleep, pt.grains);
            std::fflush(stdout);
        }
    }
    for (std::size_t c = 0; c < counts.size(); ++c) {
        if (points[c].size() < 2) continue;
        std::vector<double> n, t;
        for (const auto& p : points[c]) n.push_back(p.grains), t.push_back(p.wall_s);
        // Per-thread cost (wall time x threads per particle-step) at the largest N over that at
        // the smallest: 1.0 when a grain costs the same in any bed.
        const auto by_grains = [](const ScalingPoint& a, const ScalingPoint& b) {
            return a.grains < b.grains;
        };
        const auto [smallest, largest] =
            std::minmax_element(points[c].begin(), points[c].end(), by_grains);
        const ScalingPoint &small = *smallest, &large = *largest;
        const double ratio = (large.wall_s / large.grains) / (small.wall_s / small.grains);
        fmt::print(
            "  {} thread(s): wall time ~ N^{:.3f} (least squares over {} sizes; 1.0 = "
            "linear); per-thread cost per particle-step at N = {} over N = {}: {:.2f}x\n",
            counts[c], loglog_slope(n, t), points[c].size(), large.grains, small.grains, ratio);
    }
    return 0;
}

// Per thread: the phases of the steps run in one parallel region (dem::PhaseSeconds), and what
// the busiest thread's phases leave of the push's wall time.
void print_phases(const dem::System& s, int threads, double wall) {
    double busiest = 0;
    for (int t = 0; t < threads; ++t) {
        const dem::PhaseSeconds& p = s.scratch[static_cast<std::size_t>(t)].phases;
        const double sum = p.drift + p.drift_wait + p.forces + p.forces_wait + p.finish;
        busiest = std::max(busiest, sum);
        fmt::print(
            "    thread {}: drift {:.3f} s, wait {:.3f} s, forces {:.3f} s, wait {:.3f} s, "
            "cross sums + kick {:.3f} s ({} steps)\n",
            t, p.drift, p.drift_wait, p.forces, p.forces_wait, p.finish, p.steps);
    }
    fmt::print("    outside the phases (list builds, the serial loop): {:.3f} s of {:.3f} s\n",
               wall - busiest, wall);
}

// The 2-thread speed-up from one push run in alternating segments of `segment` steps on one and
// on two threads. Two whole pushes a minute apart see different spells of a shared machine: here
// one thread's rate alone varies by a third from one push to the next, and the ratio of two
// pushes with it. Alternating segments of about a second give both counts the same stretches of
// the push (depth, contacts) and the same spells; the ratio of their summed rates is the
// estimate, and the spread of the ratios of neighbouring segment pairs shows the noise left.
struct PairedSpeedup {
    double rate1 = 0, rate2 = 0;          // particle-steps per second over each count's segments
    std::vector<double> ratios;           // rate2 / rate1 of each pair of neighbouring segments
    std::int64_t steps1 = 0, steps2 = 0;  // the push's steps on 1 and on 2 threads
};

PairedSpeedup paired_speedup(const dem::System& bed_system, const Scene& sc,
                             const dem::BedReport& bed, double skin, std::int64_t segment) {
    dem::System s = bed_system;
    s.threads = 1;
    if (skin > 0) dem::prepare_neighbors(s, skin * bed.mean_diameter);
    dem::PenetrationState st = dem::begin_penetration(s, sc, bed, {});
    double wall[2] = {0, 0};
    std::int64_t done[2] = {0, 0};
    double last_rate1 = 0;
    PairedSpeedup out;
    for (int which = 0; !st.finished(); which ^= 1) {
        s.threads = which + 1;
        const std::int64_t before = st.steps_done, stop_at = before + segment;
        dem::PenetrationHooks hooks;
        hooks.keep_going = [&st, stop_at](const dem::System&) { return st.steps_done < stop_at; };
        const auto t0 = std::chrono::steady_clock::now();
        dem::continue_penetration(s, sc, bed, st, hooks);
        const double w = seconds_since(t0);
        const auto n = st.steps_done - before;
        wall[which] += w;
        done[which] += n;
        const double rate = static_cast<double>(s.particles.size()) * n / w;
        if (which == 0)
            last_rate1 = rate;
        else if (n * 2 >= segment)
            out.ratios.push_back(rate / last_rate1);  // not a short tail
    }
    const auto grains = static_cast<double>(s.particles.size());
    out.rate1 = wall[0] > 0 ? grains * done[0] / wall[0] : 0;
    out.rate2 = wall[1] > 0 ? grains * done[1] / wall[1] : 0;
    out.steps1 = done[0];
    out.steps2 = done[1];
    return out;
}

int bench(const std::string& scene_path, int steps, double skin, const std::string& cache_dir,
          bool phases, const RunOptions& g) {
    Scene sc = load_scene(scene_path);
    dem::System bed_system = dem::system_for_scene(sc, std::max(1, g.threads));
    const dem::BedReport bed = prepare_or_load_bed_reporting(
        bed_system, sc, cache_dir, "bench: settling the reference bed", g);
    if (steps > 0) sc.intruder.stop_depth = steps * sc.intruder.speed * bed_system.dt;
    fmt::print(
        "conepen bench: {} grains, dt = {:.3g} s, cone {:.0f} deg R = {:.1f} mm at "
        "{:.0f} mm/s, psi_bulk = {:.4f}\n",
        bed.grains, bed_system.dt, sc.intruder.shape.half_angle * 180 / kPi,
        1e3 * sc.intruder.shape.radius, 1e3 * sc.intruder.speed, bed.psi_bulk);
    double rate1 = 0;
    const std::vector<int> counts =
        g.threads > 0 ? std::vector<int>{g.threads} : std::vector<int>{1, 2};
    for (int threads : counts) {
        dem::System s = bed_system;
        s.threads = threads;
        if (skin > 0) dem::prepare_neighbors(s, skin * bed.mean_diameter);
        for (dem::ThreadScratch& t : s.scratch) t.phases = {};  // the bed's settling not counted
        const auto t0 = std::chrono::steady_clock::now();
        const dem::PenetrationReport rep = dem::run_penetration(s, sc, bed, {});
        const double wall = seconds_since(t0);
        const double rate = static_cast<double>(s.particles.size()) * rep.steps / wall;
        if (threads == 1) rate1 = rate;
        fmt::print(
            "  threads {}: {} steps in {:.2f} s = {:.3e} particle-steps/s{}; final F_z = "
            "{:.3g} N; {} list builds, {} pairs listed, {} contacts; {:.0f} bytes/grain\n",
            threads, rep.steps, wall, rate,
            threads > 1 && rate1 > 0 ? fmt::format(" (speed-up {:.2f}x)", rate / rate1) : "",
            s.last.cone_force.z, s.neighbors.builds, s.neighbors.pairs(), s.last.contact_count,
            bytes_per_grain(s));
        if (s.sleep.enabled)
            fmt::print("    sleeping grains: {} of {} asleep at the end\n", dem::asleep_count(s),
                       s.particles.size());
        if (phases) print_phases(s, dem::worker_threads(s), wall);
        std::fflush(stdout);
    }
    if (g.threads > 0) return 0;
    constexpr std::int64_t kSegment = 2000;
    const PairedSpeedup p = paired_speedup(bed_system, sc, bed, skin, kSegment);
    std::vector<double> r = p.ratios;
    std::sort(r.begin(), r.end());
    fmt::print(
        "  alternating: {} steps in segments of {} on 1 and 2 threads ({} and {} steps): "
        "{:.3e} and {:.3e} particle-steps/s, paired speed-up {:.2f}x ({} pairs: {:.2f} to "
        "{:.2f}, median {:.2f})\n",
        p.steps1 + p.steps2, kSegment, p.steps1, p.steps2, p.rate1, p.rate2, p.rate2 / p.rate1,
        r.size(), r.empty() ? 0.0 : r.front(), r.empty() ? 0.0 : r.back(),
        r.empty() ? 0.0 : r[r.size() / 2]);
    return 0;
}

}  // namespace conepen::study
