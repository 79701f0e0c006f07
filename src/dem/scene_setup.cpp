#include "dem/scene_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/time_step.hpp"
#include "dem/bed_tiling.hpp"
#include "dem/far_field.hpp"
#include "dem/integrator.hpp"
#include "dem/sleep.hpp"

namespace conepen::dem {

Materials materials_for(const MaterialSpec& m, double friction_gg, double chi,
                        const ContactSpec& laws) {
    LawChoice choice;
    choice.rolling = laws.rolling == ContactSpec::Rolling::jiang   ? RollingLaw::jiang
                     : laws.rolling == ContactSpec::Rolling::epsd3 ? RollingLaw::epsd3
                                                                   : RollingLaw::none;
    choice.liggghts_tangential = laws.tangential == ContactSpec::Tangential::liggghts;
    Materials out;
    const double E = m.youngs_modulus, nu = m.poisson_ratio, e = m.restitution;
    out.grain = make_pair_material(E, nu, E, nu, e, friction_gg, chi, choice);
    // The paper: floor "set to the same parameters as the particles" (a wall all the same).
    out.floor = make_pair_material(E, nu, E, nu, e, friction_gg, chi, choice, ContactKind::floor);
    // The cone: mu_og, and (no object stiffness in the paper) the grains' E and nu.
    out.cone = make_pair_material(E, nu, E, nu, e, m.friction_object_grain, chi, choice,
                                  ContactKind::cone);
    out.density = m.density;
    return out;
}

System system_for_scene(const Scene& sc, int threads) {
    System s;
    s.box.lx = sc.bed.width;
    s.box.ly = sc.bed.depth;
    s.box.periodic_x = sc.bed.periodic_x;
    s.box.periodic_y = sc.bed.periodic_y;
    s.box.floor = true;
    s.materials = materials_for(sc.material, sc.material.friction_grain_grain,
                                sc.material.rolling_chi, sc.contact);
    s.gravity = {0, 0, -kGravity};
    s.dt = resolved_dt(sc.numerics, scene_rayleigh_time(sc));
    s.threads = threads;
    s.max_overlap_ratio = sc.numerics.max_overlap;
    s.sleep = {sc.numerics.sleep, sc.numerics.sleep_speed, sc.numerics.sleep_load};
    s.cone.shape = sc.intruder.shape;
    s.cone.axis_x = sc.cone_axis()[0];
    s.cone.axis_y = sc.cone_axis()[1];
    s.cone.velocity = {0, 0, -sc.intruder.speed};
    s.cone.active = false;
    return s;
}

BedReport measure_bed(const System& s, const Scene& sc) {
    BedReport b;
    b.grains = static_cast<std::int64_t>(s.particles.size());
    b.mean_diameter = sc.mean_diameter();
    b.axis_x = s.cone.axis_x;
    b.axis_y = s.cone.axis_y;
    // Bulk packing, then the surface at the axis with it (core/bed_levels.hpp).
    const BedLevels levels = bed_levels(s, b.axis_x, b.axis_y, b.mean_diameter,
                                        sc.bed.packing_fraction, sc.intruder.shape.radius);
    b.psi_bulk = levels.psi_bulk;
    b.surface_z = levels.surface_z;
    return b;
}

const char* bed_stage_name(BedStage stage) {
    return stage == BedStage::deposition ? "deposition" : "relaxation";
}

namespace {
// The settle() hook of one stage: the stage's state for `progress`.
std::function<void(const SettleState&)> stage_hook(const BedProgress& progress, BedStage stage,
                                                   const SettleResult& deposition) {
    if (!progress) return {};
    return [&progress, stage, &deposition](const SettleState& st) {
        progress(BedPreparationState{stage, st, deposition});
    };
}

const SettleState* resumed_stage(const BedPreparationState* resume, BedStage stage) {
    if (!resume) return nullptr;
    if (resume->stage != stage)
        throw RuntimeFailure(fmt::format("a bed preparation cannot resume its {} from the {}",
                                         bed_stage_name(stage), bed_stage_name(resume->stage)));
    return &resume->settle;
}
}  // namespace

SettleResult deposit_bed(System& s, const Scene& sc, const BedProgress& progress,
                         const BedPreparationState* resume) {
    const PreparationSpec& prep = sc.bed.preparation;
    const SettleState* from = resumed_stage(resume, BedStage::deposition);
    s.materials = materials_for(sc.material, prep.friction, prep.rolling_chi, sc.contact);
    // A tiled bed (dem/bed_tiling.hpp) is poured and settled in its tile's box, here and when a
    // checkpoint of the deposition resumes.
    const bool tiled = prep.tiles_x * prep.tiles_y > 1;
    const double full_x = s.box.lx, full_y = s.box.ly;
    s.box.lx = full_x / prep.tiles_x;
    s.box.ly = full_y / prep.tiles_y;
    double min_time = 0;
    if (!from) {
        const auto d = sc.scaled_diameters();
        const std::int64_t n =
            grain_count_for(s.box.lx * s.box.ly, sc.bed.height, sc.bed.packing_fraction,
                            mean_grain_volume(sc.material, sc.bed.grain_scale));
        if (n < 1) throw RuntimeFailure("the bed would hold no grain");
        insert_lattice(s, d, sc.material.number_ratio, n, sc.numerics.seed);
        prepare_neighbors(s, sc.numerics.skin * sc.mean_diameter());
        initialize(s);
        // The grains need about sqrt(2 h_insert / g) to land; never stop settling before that.
        double z_top = 0;
        for (const auto& x : s.particles.position) z_top = std::max(z_top, x.z);
        min_time = 1.5 * std::sqrt(2 * z_top / kGravity);
    }
    const SettleResult none;
    SettleResult done = settle(s, prep.kinetic_energy_per_grain, prep.max_time, min_time,
                               stage_hook(progress, BedStage::deposition, none), from);
    if (tiled) {
        s.particles = tiled_particles(s.particles, s.box, prep.tiles_x, prep.tiles_y);
        s.box.lx = full_x;
        s.box.ly = full_y;
        s.neighbors.reference_position.clear();
        s.block_start.clear();
        initialize(s);
    }
    return done;
}

BedReport relax_bed(System& s, const Scene& sc, const SettleResult& deposition,
                    const BedProgress& progress, const BedPreparationState* resume) {
    const PreparationSpec& prep = sc.bed.preparation;
    const SettleState* from = resumed_stage(resume, BedStage::relaxation);
    s.materials = materials_for(sc.material, sc.material.friction_grain_grain,
                                sc.material.rolling_chi, sc.contact);
    const SettleResult relaxation =
        settle(s, prep.kinetic_energy_per_grain, prep.max_time, 0.02,
               stage_hook(progress, BedStage::relaxation, deposition), from);
    BedReport b = measure_bed(s, sc);
    b.preparation = deposition;
    b.relaxation = relaxation;
    return b;
}

BedReport prepare_bed(System& s, const Scene& sc, const BedProgress& progress,
                      const BedPreparationState* resume) {
    if (resume && resume->stage == BedStage::relaxation)
        return relax_bed(s, sc, resume->deposition, progress, resume);
    const SettleResult deposition = deposit_bed(s, sc, progress, resume);
    return relax_bed(s, sc, deposition, progress);
}

namespace {

constexpr std::int64_t kReleaseCheckEvery = 10;  // steps between far-field release checks
constexpr std::int64_t kSleepCheckEvery = 100;   // steps between sleep checks (dem/sleep.hpp)

// The frame depths of a push, ascending; depths within 1 nm of each other (the last of
// frames_per_run and of the window frames are both final_depth) give one frame.
std::vector<double> sorted_frame_depths(const Scene& sc, double final_depth) {
    std::vector<double> depths = sc.outputs.frame_depths;
    for (int k = 1; k <= sc.outputs.frames_per_run; ++k)
        depths.push_back(final_depth * k / sc.outputs.frames_per_run);
    for (double z : window_frame_depths(sc, final_depth)) depths.push_back(z);
    std::sort(depths.begin(), depths.end());
    depths.erase(
        std::unique(depths.begin(), depths.end(), [](double a, double b) { return b - a < 1e-9; }),
        depths.end());
    return depths;
}

void emit_sample(const System& s, const BedReport& bed, PenetrationState& st,
                 const PenetrationHooks& hooks) {
    const double overlap = std::max(st.overlap_since_sample, s.last.max_overlap_ratio);
    st.overlap_since_sample = 0;
    if (!hooks.sample) return;
    hooks.sample({s.step, s.time, s.cone.tip_z, bed.surface_z - s.cone.tip_z, s.last.cone_force,
                  kinetic_energy(s), s.last.contact_count, overlap});
}

// Steps from a count k to the next multiple of `every` (every when k is one).
std::int64_t to_multiple(std::int64_t k, std::int64_t every) { return every - k % every; }

// Steps until a clock that grows by `per_step` a step reaches `target`, less one for the
// rounding of the clock's running sum (so a chunk never passes the step that reaches it).
std::int64_t steps_before(double now, double target, double per_step) {
    if (!(per_step > 0)) return std::numeric_limits<std::int64_t>::max();
    const double m = std::ceil((target - now) / per_step) - 1;
    return m < 1      ? 1
           : m > 1e15 ? std::numeric_limits<std::int64_t>::max()
                      : static_cast<std::int64_t>(m);
}

// The longest run of steps the penetration loop may take in one advance() before its body
// is due: only its last step can be a sample, a release check, an energy check, a progress
// report or a frame, so the body runs there and the steps before it need only the StepHook.
// kMaxChunk keeps stop requests and checkpoints (checked by the body) within a few ms.
constexpr std::int64_t kMaxChunk = 200;

struct ChunkEvents {
    std::int64_t total, every, progress_every;
    bool release, progress, sleep;
    const std::vector<double>& depths;
    const std::vector<double>& times;
};

std::int64_t chunk_length(const System& s, const BedReport& bed, const PenetrationState& st,
                          const ChunkEvents& ev, const EnergyWatch& watch) {
    const std::int64_t k = st.steps_done;
    std::int64_t n = std::min({kMaxChunk, ev.total - k, to_multiple(k, ev.every)});
    if (ev.release) n = std::min(n, to_multiple(k, kReleaseCheckEvery));
    if (ev.sleep) n = std::min(n, to_multiple(k, kSleepCheckEvery));
    if (ev.progress) n = std::min(n, to_multiple(k, ev.progress_every));
    if (const std::int64_t c = watch.steps_to_check(s); c > 0) n = std::min(n, c);
    if (static_cast<std::size_t>(st.next_frame) < ev.depths.size() && s.cone.active)
        n = std::min(n, steps_before(bed.surface_z - s.cone.tip_z, ev.depths[st.next_frame] - 1e-12,
                                     -s.cone.velocity.z * s.dt));
    if (static_cast<std::size_t>(st.next_time) < ev.times.size())
        n = std::min(n, steps_before(s.time - st.start_time, ev.times[st.next_time] - 1e-15, s.dt));
    return std::max<std::int64_t>(n, 1);
}

}  // namespace

PenetrationState begin_penetration(System& s, const Scene& sc, const BedReport& bed,
                                   const PenetrationHooks& hooks) {
    // A bed too sparse for a surface (one grain, a few grains: psi_bulk 0 between 2 d and the
    // expected surface) gives z_s = 0/0 or inf: refuse rather than push from a NaN height.
    if (!(std::isfinite(bed.surface_z) && bed.surface_z > 0 && bed.psi_bulk > 0))
        throw RuntimeFailure(fmt::format(
            "the bed has no measurable free surface ({} grain(s), psi_bulk = {:.3g}, {}): too "
            "few grains to push a cone into; raise bed.packing_fraction or bed.height",
            bed.grains, bed.psi_bulk,
            std::isfinite(bed.surface_z) ? fmt::format("z_s = {:.3g} m", bed.surface_z)
                                         : std::string("no z_s")));
    PenetrationState st;
    // Start start_gap above z_s, raised just enough that no grain touches the cone: the
    // lowest such tip height, found by bisection (raising the cone only removes contacts).
    auto touches_any = [&](double tip_z) {
        Cone c = s.cone;
        c.tip_z = tip_z;
        const ConeShapeCache shape(c);
        const Particles& p = s.particles;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (cone_contact(c, shape, s.box, p.position[i], p.radius[i]).touching) return true;
        return false;
    };
    double lo = bed.surface_z + sc.intruder.start_gap;
    if (touches_any(lo)) {
        double hi = lo;
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            hi = std::max(hi, s.particles.position[i].z + s.particles.radius[i]);
        hi += 1e-9;
        for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
            const double mid = 0.5 * (lo + hi);
            (touches_any(mid) ? lo : hi) = mid;
        }
        lo = hi;
    }
    s.cone.tip_z = lo;
    s.cone.active = true;
    st.start_tip_z = s.cone.tip_z;
    st.final_depth = sc.intruder.final_depth();
    const double travel = s.cone.tip_z - (bed.surface_z - st.final_depth);  // [m]
    const double steps = std::ceil(travel / (sc.intruder.speed * s.dt));
    if (!(steps >= 1 && steps < 9e18))
        throw RuntimeFailure(
            fmt::format("the push from tip height {:.6g} m to z_p = {:.6g} m at "
                        "{:.6g} m/s would take {:.6g} steps of {:.3g} s",
                        s.cone.tip_z, st.final_depth, sc.intruder.speed, steps, s.dt));
    st.total_steps = static_cast<std::int64_t>(steps);
    st.start_time = s.time;
    if (sc.numerics.freeze_beyond > 0)
        st.frozen_grains = freeze_far_field(
            s, bed.surface_z,
            freeze_zone(sc.numerics.freeze_beyond, sc.intruder.shape.radius, st.final_depth));
    initialize(s);  // forces with the cone in place (and without the frozen pairs)
    if (st.frozen_grains > 0) record_frozen_loads(s);
    emit_sample(s, bed, st, hooks);
    return st;
}

bool continue_penetration(System& s, const Scene& sc, const BedReport& bed, PenetrationState& st,
                          const PenetrationHooks& hooks, const EnergyWatchSettings& watch_settings,
                          EnergyWatchStats* stats) {
    const std::vector<double> depths = sorted_frame_depths(sc, st.final_depth);
    std::vector<double> times = sc.outputs.frame_times;
    std::sort(times.begin(), times.end());
    const auto n_depths = static_cast<std::int64_t>(depths.size());
    const auto n_times = static_cast<std::int64_t>(times.size());
    const std::int64_t total = st.total_steps;
    const int every = sc.numerics.force_every;
    const std::int64_t progress_every = std::max<std::int64_t>(every, total / 200);
    EnergyWatch watch(watch_settings);
    watch.start(s);
    const double release = st.frozen_grains > 0 ? sc.numerics.freeze_release : 0.0;
    bool rebase_watch = false;
    const ChunkEvents events{
        total,           every,  progress_every, release > 0, bool(hooks.progress),
        s.sleep.enabled, depths, times};
    // The steps of a chunk before its last only add to the energy watch's cone work and to
    // the peak overlap since the last sample, as the body below would.
    const StepHook plain_step = [&](const System& sys) {
        watch.accumulate_work(sys);
        st.overlap_since_sample = std::max(st.overlap_since_sample, sys.last.max_overlap_ratio);
    };
    while (st.steps_done < total) {
        // After a release the watch takes a new baseline after the next step: one step then.
        const std::int64_t n = rebase_watch ? 1 : chunk_length(s, bed, st, events, watch);
        if (n > 1) {
            advance(s, n - 1, plain_step);
            st.steps_done += n - 1;
        }
        advance(s, 1);
        if (rebase_watch) {
            // Released grains bring their weight's potential energy and the springs of their
            // newly listed pairs into the sum: a new baseline, not a gain.
            watch.start(s);
            rebase_watch = false;
        }
        watch.after_step(s);
        if (release > 0 && (st.steps_done + 1) % kReleaseCheckEvery == 0) {
            const std::int64_t n = release_disturbed(s, release, s.materials.density);
            st.released_grains += n;
            rebase_watch = n > 0;
        }
        if (s.sleep.enabled && (st.steps_done + 1) % kSleepCheckEvery == 0) {
            const std::int64_t asleep = fall_asleep(s, kSleepCheckEvery * s.dt);
            ++st.sleep_checks;
            st.asleep_share_sum += static_cast<double>(asleep) / s.particles.size();
        }
        st.overlap_since_sample = std::max(st.overlap_since_sample, s.last.max_overlap_ratio);
        const std::int64_t k1 = ++st.steps_done;
        const double depth = bed.surface_z - s.cone.tip_z;
        if (k1 % every == 0 || k1 == total) emit_sample(s, bed, st, hooks);
        while (st.next_frame < n_depths && depth >= depths[st.next_frame] - 1e-12) {
            if (hooks.frame) hooks.frame(s, depth);
            ++st.next_frame;
        }
        while (st.next_time < n_times && s.time - st.start_time >= times[st.next_time] - 1e-15) {
            if (hooks.frame) hooks.frame(s, depth);
            ++st.next_time;
        }
        if (hooks.progress && k1 % progress_every == 0)
            hooks.progress(static_cast<double>(k1) / total);
        if (hooks.keep_going && !hooks.keep_going(s)) break;
    }
    if (stats) *stats = {watch.checks(), watch.largest_relative_growth()};
    return st.finished();
}

PenetrationReport run_penetration(System& s, const Scene& sc, const BedReport& bed,
                                  const PenetrationHooks& hooks, const EnergyWatchSettings& watch) {
    PenetrationState st = begin_penetration(s, sc, bed, hooks);
    PenetrationReport rep;
    continue_penetration(s, sc, bed, st, hooks, watch, &rep.energy);
    rep.steps = st.steps_done;
    rep.start_tip_z = st.start_tip_z;
    rep.final_depth = st.final_depth;
    return rep;
}

}  // namespace conepen::dem
