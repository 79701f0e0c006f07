#include "study/bed_cache.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/version.hpp"
#include "io/engine_state.hpp"
#include "study/run_options.hpp"

namespace conepen::study {

namespace {
std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}
}  // namespace

namespace {

// What the deposition depends on: the grains, their E, nu, e and density, the box, the
// preparation protocol, dt, seed, skin and contact laws (not mu_gg, mu_og or chi:
// dem::deposit_bed).
std::string deposit_key_text(const Scene& sc, double dt) {
    const MaterialSpec& m = sc.material;
    const BedSpec& b = sc.bed;
    std::string k = fmt::format("conepen {} deposit v1|", kVersion);
    for (double d : m.diameters) k += fmt::format("{:.17g},", d);
    for (double r : m.number_ratio) k += fmt::format("{:.17g},", r);
    k += fmt::format("|{:.17g}|{:.17g}|{:.17g}|{:.17g}|", m.density, m.youngs_modulus,
                     m.poisson_ratio, m.restitution);
    k += fmt::format("{:.17g}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{}{}|", b.width, b.depth, b.height,
                     b.packing_fraction, b.grain_scale, b.periodic_x, b.periodic_y);
    k += fmt::format("{:.17g}|{:.17g}|{:.17g}|{:.17g}|", b.preparation.friction,
                     b.preparation.rolling_chi, b.preparation.kinetic_energy_per_grain,
                     b.preparation.max_time);
    k += fmt::format("{:.17g}|{}|{:.17g}|", dt, sc.numerics.seed, sc.numerics.skin);
    k += fmt::format("{}|{}", rolling_name(sc.contact.rolling),
                     tangential_name(sc.contact.tangential));
    if (b.preparation.tiles_x * b.preparation.tiles_y > 1)  // keys of untiled beds unchanged
        k += fmt::format("|tiles {}x{}", b.preparation.tiles_x, b.preparation.tiles_y);
    return k;
}

}  // namespace

std::string bed_deposit_key(const Scene& sc, double dt) {
    return fmt::format("{:016x}", fnv1a(deposit_key_text(sc, dt)));
}

std::string bed_cache_key(const Scene& sc, double dt) {
    const MaterialSpec& m = sc.material;
    return fmt::format(
        "{:016x}",
        fnv1a(fmt::format("{}|bed v2|{:.17g}|{:.17g}|{:.17g}", deposit_key_text(sc, dt),
                          m.friction_grain_grain, m.friction_object_grain, m.rolling_chi)));
}

dem::BedReport prepare_or_load_bed(dem::System& s, const Scene& sc, const std::string& cache_dir,
                                   const dem::BedProgress& progress, bool* from_cache,
                                   const dem::BedPreparationState* resume,
                                   std::int64_t* steps_loaded) {
    if (from_cache) *from_cache = false;
    if (steps_loaded) *steps_loaded = 0;
    if (cache_dir.empty()) return dem::prepare_bed(s, sc, progress, resume);
    namespace fs = std::filesystem;
    const std::string key = bed_cache_key(sc, s.dt);
    const std::string bed_path = (fs::path(cache_dir) / ("bed_" + key + ".h5")).string();
    // The deposited bed is shared by the materials that differ only in friction and chi.
    const std::string dkey = bed_deposit_key(sc, s.dt);
    const std::string deposit_path = (fs::path(cache_dir) / ("deposit_" + dkey + ".h5")).string();
    if (!resume) {
        // The cached bed reports the deposition and relaxation that made it, as it did when
        // it was prepared: /bed does not depend on the cache.
        dem::SettleResult relaxation, deposition;
        const auto deposited = read_state_file_settling(deposit_path, dkey);
        if (deposited && load_state_file(bed_path, s, key, &relaxation)) {
            deposition = *deposited;
            if (from_cache) *from_cache = true;
            if (steps_loaded) *steps_loaded = deposition.steps + relaxation.steps;
            dem::BedReport b = dem::measure_bed(s, sc);
            b.preparation = deposition;
            b.relaxation = relaxation;
            return b;
        }
    }
    const bool relaxing = resume && resume->stage == dem::BedStage::relaxation;
    dem::SettleResult deposition;
    if (relaxing) {
        deposition = resume->deposition;
    } else if (resume || !load_state_file(deposit_path, s, dkey, &deposition)) {
        deposition = dem::deposit_bed(s, sc, progress, resume);
        fs::create_directories(cache_dir);
        save_state_file(deposit_path, s, dkey, deposition);
    } else if (steps_loaded) {
        *steps_loaded = deposition.steps;
    }
    dem::BedReport b = dem::relax_bed(s, sc, deposition, progress, relaxing ? resume : nullptr);
    fs::create_directories(cache_dir);
    save_state_file(bed_path, s, key, b.relaxation);
    return b;
}

std::string bed_progress_note(const dem::BedPreparationState& b) {
    return fmt::format("{}: t = {:.3f} s, KE/grain = {:.2e} J",
                       b.stage == dem::BedStage::deposition ? "preparing bed" : "relaxing bed",
                       b.settle.result.time, b.settle.result.kinetic_energy_per_grain);
}

dem::BedReport prepare_or_load_bed_reporting(dem::System& s, const Scene& sc,
                                             const std::string& cache_dir, const std::string& task,
                                             const RunOptions& o) {
    const auto pr = progress_for(o, task);
    bool cached = false;
    const dem::BedReport bed = prepare_or_load_bed(
        s, sc, cache_dir,
        [&](const dem::BedPreparationState& b) { pr->note(bed_progress_note(b)); }, &cached);
    pr->done(bed_done_note(bed, cached));
    return bed;
}

std::string bed_done_note(const dem::BedReport& bed, bool from_cache) {
    const std::string z_s = std::isfinite(bed.surface_z)
                                ? fmt::format("z_s = {:.2f} mm", 1e3 * bed.surface_z)
                                : std::string("z_s unknown (too few grains for a surface)");
    return fmt::format("{} grains, psi_bulk = {:.4f}, {}{}", bed.grains, bed.psi_bulk, z_s,
                       from_cache ? ", loaded from the cache" : "");
}

}  // namespace conepen::study
