#include "study/sandpile_summary.hpp"

#include <cmath>

#include "core/units.hpp"
#include "io/run_file.hpp"
#include "io/sandpile_record.hpp"

namespace conepen::study {

namespace {

// A JSON number, or null for NaN (JSON has no NaN).
nlohmann::json number_or_null(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json sandpile_summary(const std::string& run_path, const std::string& run_name,
                                const std::string& material) {
    const SandpileRecord rec = read_sandpile_record(run_path);  // InputError unless a pile run
    const RunReader r(run_path);
    const Provenance p = r.provenance();
    const double grains = r.scalar("bed", "grains") + r.scalar("bed", "base_grains");
    const double steps = r.frame_names().empty()
                             ? 0.0
                             : static_cast<double>(r.read_frame(r.frame_names().back()).step);
    nlohmann::json j;
    j["run"] = run_name;
    j["material"] = material;
    j["phi_paper_deg"] = number_or_null(rad_to_deg(rec.phi_paper));
    j["phi_measured_deg"] = number_or_null(rad_to_deg(rec.phi));
    j["phi_measured_se_deg"] = number_or_null(rad_to_deg(rec.se()));
    j["phi_se_fit_deg"] = number_or_null(rad_to_deg(rec.se_fit));
    j["phi_se_sectors_deg"] = number_or_null(rad_to_deg(rec.se_sectors));
    j["fit_status"] = rec.fit_status;
    j["n_particles"] = static_cast<std::int64_t>(grains);
    j["n_poured"] = static_cast<std::int64_t>(r.scalar("bed", "grains"));
    j["n_steps"] = static_cast<std::int64_t>(steps);
    j["wall_s"] = p.wall_s;
    // The grains the steps moved (simulate_sandpile.cpp); files without the count: all grains.
    const double particle_steps = r.has_scalar("bed", "moving_particle_steps")
                                      ? r.scalar("bed", "moving_particle_steps")
                                      : grains * steps;
    j["particle_steps_per_s"] = p.wall_s > 0 ? particle_steps / p.wall_s : 0.0;
    j["settled"] = r.scalar("bed", "settled") != 0.0;
    j["asleep_share"] = r.has_scalar("bed", "asleep_share") ? r.scalar("bed", "asleep_share") : 0.0;
    return j;
}

SandpileProfileData read_sandpile_profile(const std::string& run_path) {
    const SandpileRecord rec = read_sandpile_record(run_path);
    SandpileProfileData d;
    d.material = rec.material;
    d.r = rec.surface_r;
    d.h = rec.surface_h;
    if (rec.ok()) {
        d.phi = rec.phi;
        d.slope = std::tan(rec.phi);
        d.intercept = rec.apex_h;
        d.r_from = rec.r_lo;
        d.r_to = rec.r_hi;
    }
    return d;
}

}  // namespace conepen::study
