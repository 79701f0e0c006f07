// `conepen analyze RUN.h5`: velocity fields and the stagnant zone (SZ) of a finished run
// (analysis/analyze_run.hpp), written into the run file under /analysis (layout in
// io/run_analysis.hpp) and into summary.json beside it. Prints beta_meas against
// beta_pred = pi/4 - phi/2 (Iikawa & Katsuragi, Sec. 3.2) and whether Theta > beta_pred, i.e.
// whether an SZ is expected.
#include "study/analyze_run_file.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/units.hpp"
#include "io/sandpile_record.hpp"
#include "study/analysis_record.hpp"
#include "study/run_summary.hpp"

#ifdef CONEPEN_HAVE_ANALYSIS
#include <omp.h>

#include "analysis/analysis_json.hpp"
#include "analysis/analyze_run.hpp"
#include "io/run_analysis.hpp"
#include "io/run_file.hpp"
#include "models/model_angles.hpp"
#endif

namespace conepen::study {

// A sandpile run has no cone: its phi was fitted when it was simulated.
static void refuse_sandpile_run(const std::string& run) {
    if (!is_sandpile_run(run)) return;
    const SandpileRecord rec = read_sandpile_record(run);
    throw InputError({run, 0, "/sandpile"},
                     rec.ok() ? fmt::format("phi = {:.1f} +- {:.1f} deg", rad_to_deg(rec.phi),
                                            rad_to_deg(rec.se()))
                              : rec.fit_status,
                     "a sandpile run: `conepen analyze` analyses penetration runs; this run's "
                     "angle of repose was fitted when it was simulated and is in /sandpile "
                     "(`conepen info` shows it)",
                     "a penetration run");
}

#ifdef CONEPEN_HAVE_ANALYSIS

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The summary.json keys of an analysis (SI, angles in degrees); beta_pred_deg uses the
// paper's phi, beta_pred_measured_phi_deg the measured one.
json summary_of(const analysis::AnalysisResult& r, double radius, double psi, double wall_s) {
    json j = analysis::to_json(r, /*with_grids=*/false);
    json s;
    for (const char* key : {"eps", "sz_found", "sz_status", "sz_grains", "sz_depth_m",
                            "sz_max_radius_m", "sz_volume_m3", "beta_meas_deg", "beta_ci_deg",
                            "beta_fit_status", "beta_fit_points", "sz_apex_depth_m", "theta_deg"})
        s[key] = j.at(key);
    s["phi_paper_deg"] = j["phi_deg"]["paper"];
    s["beta_pred_deg"] = j["beta_pred_deg"]["paper_phi"];
    s["sz_expected"] = j["sz_expected"]["paper_phi"];
    if (r.measured_phi.phi) {
        s["phi_measured_deg"] = j["phi_deg"]["measured"];
        s["beta_pred_measured_phi_deg"] = j["beta_pred_deg"]["measured_phi"];
        s["sz_expected_measured_phi"] = j["sz_expected"]["measured_phi"];
    }
    s["sz_grain_volume_m3"] = j["sz_grain_volume_m3"];
    s.update(virtual_mass_keys(r.sz.grain_volume, psi, r.theta, radius, r.tip_depth));
    for (json& e : j["by_eps"])
        e.update(virtual_mass_keys(e["sz_grain_volume_m3"].get<double>(), psi, r.theta, radius,
                                   r.tip_depth));
    s["sz_by_eps"] = j["by_eps"];
    const json& face = j["face_layer"];
    s["face_grains"] = face["grains"];
    s["face_speed_min"] = face["speed_min"];
    s["face_speed_q25"] = face["speed_q25"];
    s["face_speed_median"] = face["speed_median"];
    s["analysis_window"] = j["window"];
    // The zone as the rigid region of the field, by both definitions (rigid_zone.hpp).
    const json& rz = j["rigid_zone"];
    s["zone_slip"] = rz["slip"];
    for (const auto& [key, name] :
         {std::pair{"half_jump", "half_jump"}, std::pair{"shear_ridge", "ridge"}}) {
        const json& z = rz[key];
        s[fmt::format("beta_{}_deg", name)] = z["beta_meas_deg"];
        s[fmt::format("beta_{}_ci_deg", name)] = z["beta_ci_deg"];
        s[fmt::format("beta_{}_status", name)] = z["beta_fit_status"];
        s[fmt::format("zone_{}", name)] = z["zone"];
    }
    s["analysis_wall_s"] = wall_s;
    return s;
}

// An existing summary.json as an object (empty when there is none); InputError when it is not
// a JSON object, so that nothing is written over a file that cannot be merged.
json read_summary(const fs::path& path) {
    if (!fs::exists(path)) return json::object();
    std::ifstream in(path);
    json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object())
        throw InputError({path.string(), 0, ""}, "", "not a JSON object: cannot merge into it",
                         "a JSON object, or no file");
    return j;
}

void write_summary(const fs::path& path, const json& j) {
    write_file_atomically(path.string(), j.dump(2) + "\n");
}

std::string sz_line(const analysis::StagnantZone& sz) {
    if (!sz.found) return "no attached SZ";
    return fmt::format("attached SZ, {} grains, reaching {:.2f} mm {} the tip, volume {:.3g} m^3",
                       sz.grains, 1e3 * std::abs(sz.depth), sz.depth >= 0.0 ? "below" : "above",
                       sz.volume);
}

std::string field_zone_line(const analysis::RigidZone& z, double confidence) {
    if (z.status != analysis::RigidZoneStatus::ok) return analysis::to_string(z.status);
    if (z.beta.status != analysis::BetaFitStatus::ok)
        return fmt::format("beta not fitted ({})", analysis::to_string(z.beta.status));
    return fmt::format("beta = {:.1f} deg, {:.0f} % CI [{:.1f}, {:.1f}] deg, {} points{}",
                       rad_to_deg(z.beta.beta), 100 * confidence, rad_to_deg(z.beta.ci_lo),
                       rad_to_deg(z.beta.ci_hi), z.beta.points,
                       z.zone ? "" : ": no zone (the flank does not leave the face)");
}

void print_prediction(const char* which, const analysis::BetaPrediction& p, double theta) {
    if (!p.phi || !p.beta_pred || !p.sz_expected) return;
    fmt::print(
        "beta_pred  {:.1f} deg = 45 deg - phi/2 with the {} phi = {:.1f} deg: Theta = "
        "{:.1f} deg {} beta_pred, {}\n",
        rad_to_deg(*p.beta_pred), which, rad_to_deg(*p.phi), rad_to_deg(theta),
        *p.sz_expected ? ">" : "<=",
        *p.sz_expected ? "an SZ is expected" : "no SZ is expected (sharp cone)");
}

}  // namespace

int analyze(const AnalyzeArgs& args, const RunOptions& g) {
    refuse_sandpile_run(args.run);
    if (!(args.eps > 0.0 && args.eps < 1.0))
        throw InputError({"", 0, "--eps"}, fmt::format("{}", args.eps),
                         "SZ threshold on |v - v_cone| / |v_cone|", "0 < eps < 1");
    analysis::AnalysisOptions o;
    o.eps = args.eps;
    o.eps_variants.clear();
    for (double e : {0.05, 0.10, 0.20})
        if (std::abs(e - args.eps) > 1e-12) o.eps_variants.push_back(e);
    if (!std::isnan(args.phi_measured_deg)) {
        o.phi_measured = deg_to_rad(args.phi_measured_deg);
        models::check_repose_angle(*o.phi_measured, "--phi-measured");
    }
    if (g.threads > 0) omp_set_num_threads(g.threads);
    // analyze rewrites the run file and its summary.json: one writer at a time.
    const FileLock lock(run_lock_path(args.run), "run file " + args.run, g.quiet);

    const fs::path summary_path = fs::path(args.run).parent_path() / "summary.json";
    json summary;
    FrameStamp last;
    analysis::AnalysisResult r;
    double wall_s = 0.0, radius = 0.0, psi = 0.0;
    {
        const RunReader run(args.run);  // InputError (exit 2) unless complete
        if (!std::isnan(args.window_depth_mm)) {
            if (!(args.window_depth_mm > 0.0) || !std::isfinite(args.window_depth_mm))
                throw InputError({"", 0, "--window-depth"},
                                 fmt::format("{} mm", args.window_depth_mm),
                                 "tip travel of the averaging window", "> 0 mm");
            o.window_travel_d = 1e-3 * args.window_depth_mm / run.scalar("bed", "mean_diameter");
        }
        summary = read_summary(summary_path);
        const std::vector<FrameStamp> stamps = frame_stamps(args.run);
        auto it = stamps.rbegin();
        while (it != stamps.rend() && !std::isfinite(it->tip_z)) ++it;
        if (it == stamps.rend())
            throw InputError({args.run, 0, "/frames"}, "no frame with a cone tip",
                             "nothing to analyse", "frames with a finite tip_z");
        last = *it;
        const auto t0 = std::chrono::steady_clock::now();
        r = analysis::analyze_run(run, o, last.name);
        radius = run.scalar("scene", "intruder/radius");
        psi = run.scalar("bed", "psi_bulk");
        wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    write_run_analysis(args.run, record_of(r, last));
    json fresh = summary_of(r, radius, psi, wall_s);
    if (!r.measured_phi.phi) {  // keys of an earlier analysis with a measured phi go stale
        summary.erase("beta_pred_measured_phi_deg");
        summary.erase("sz_expected_measured_phi");
    }
    for (auto& [key, value] : fresh.items()) summary[key] = value;
    write_summary(summary_path, summary);
    if (!args.print_result) return 0;

    fmt::print("run file   {}\n", args.run);
    fmt::print(
        "window     {} frame(s) ending at /frames/{}, z_p = {:.2f} mm, tip travel {:.2f} "
        "mm, d = {:.2f} mm, Theta = {:.1f} deg\n",
        r.frames, last.name, 1e3 * r.tip_depth, 1e3 * r.tip_travel, 1e3 * r.mean_diameter,
        rad_to_deg(r.theta));
    fmt::print("SZ         eps = {:.2f}: {}\n", r.sz.eps, sz_line(r.sz));
    for (const analysis::StagnantZone& v : r.sz_variants)
        fmt::print("           eps = {:.2f}: {}\n", v.eps, sz_line(v));
    if (r.sz.found && r.sz.beta.status == analysis::BetaFitStatus::ok)
        fmt::print("beta_meas  {:.1f} deg, {:.0f} % CI [{:.1f}, {:.1f}] deg, {} flank points\n",
                   rad_to_deg(r.sz.beta.beta), 100 * o.confidence, rad_to_deg(r.sz.beta.ci_lo),
                   rad_to_deg(r.sz.beta.ci_hi), r.sz.beta.points);
    else
        fmt::print("beta_meas  none ({})\n",
                   r.sz.found ? analysis::to_string(r.sz.beta.status) : "no attached SZ");
    const json vm = fresh["sz_virtual_mass_factor"];
    if (vm.is_number())
        fmt::print(
            "f_SZ       {:.3f}: cone and zone together, over the buried cone's volume "
            "(beta_eff = {:.1f} deg, the cone on R_p of that volume)\n",
            vm.get<double>(), fresh["beta_eff_deg"].get<double>());
    if (r.face.grains > 0)
        fmt::print(
            "face       {} grains on the face, |v - v_cone| / |v_cone|: min {:.2f} (an SZ "
            "attaches at eps above it), quartile {:.2f}, median {:.2f}\n",
            r.face.grains, r.face.speed_min, r.face.speed_q25, r.face.speed_median);
    else
        fmt::print("face       no grain on the face\n");
    if (!r.rigid.shear_rate.empty())
        fmt::print(
            "field zone half jump:  {}\n"
            "           shear ridge: {}\n"
            "           (the face layer slips at {:.2f} of |v_cone| relative to the cone)\n",
            field_zone_line(r.rigid.half_jump, o.confidence),
            field_zone_line(r.rigid.shear_ridge, o.confidence), r.rigid.slip);
    print_prediction("paper's", r.paper_phi, r.theta);
    print_prediction("measured", r.measured_phi, r.theta);
    if (!r.sz.found &&
        (r.paper_phi.sz_expected.value_or(false) || r.measured_phi.sz_expected.value_or(false)))
        fmt::print("           no attached SZ at eps = {:.2f}, although one is expected: {}\n",
                   r.sz.eps,
                   r.face.grains > 0
                       ? fmt::format("the slowest face grain is {:.2f} off the cone's velocity",
                                     r.face.speed_min)
                       : std::string("no grain touches the face"));
    if (!r.paper_phi.phi && !r.measured_phi.phi)
        fmt::print("beta_pred  unknown: the run gives no phi (pass --phi-measured DEG)\n");
    fmt::print("analysis   {:.2f} s; wrote /analysis into {} and {}\n", wall_s, args.run,
               summary_path.string());
    return 0;
}

#else

int analyze(const AnalyzeArgs& args, const RunOptions&) {
    refuse_sandpile_run(args.run);
    throw RuntimeFailure("conepen was built without the CGAL analysis (CONEPEN_WITH_CGAL=OFF)");
}

#endif

}  // namespace conepen::study
