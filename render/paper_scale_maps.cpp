#include "paper_scale_maps.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/cone_geometry.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/run_analysis.hpp"
#include "run_views.hpp"
#include "section_layout.hpp"

namespace conepen::render {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Longest edge of the grains' zone outline, as for a run's section: 2 mean diameters [d].
constexpr double kMaxSzEdgeD = 2.0;
constexpr const char* kFolderPrefix = "data/reference/paper_scale/";

json read_stored(const fs::path& file) {
    std::ifstream in(file);
    if (!in)
        throw InputError({file.string(), 0, ""}, "", "missing or unreadable",
                         "a file written by data/reference/export_paper_scale.py");
    json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object())
        throw InputError({file.string(), 0, ""}, "", "not a JSON object",
                         "a file written by data/reference/export_paper_scale.py");
    return j;
}

double number(const json& j, const char* key, const std::string& where) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number())
        throw InputError({where, 0, key}, it == j.end() ? "" : it->dump(),
                         "missing or not a number");
    return it->get<double>();
}

// A stored array of numbers, null for an empty cell (NaN).
std::vector<double> values(const json& j, const char* key, const std::string& where) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_array())
        throw InputError({where, 0, key}, "", "missing or not an array", "numbers or null");
    std::vector<double> out;
    out.reserve(it->size());
    for (const json& v : *it) out.push_back(v.is_number() ? v.get<double>() : std::nan(""));
    return out;
}

// The folder of a paper-scale entry, inside data/reference/paper_scale/ (the index is a stored
// file, but a hand-edited one must not send the renders elsewhere).
fs::path stored_folder(const json& run) {
    const std::string folder = run.value("folder", "");
    const std::string rest = folder.rfind(kFolderPrefix, 0) == 0
                                 ? folder.substr(std::string(kFolderPrefix).size())
                                 : std::string();
    if (rest.empty() || rest.find('/') != std::string::npos || rest == "." || rest == "..")
        throw InputError({"study.json", 0, "paper_scale.runs[].folder"}, folder,
                         "not a folder of the stored paper-scale runs",
                         std::string(kFolderPrefix) + "<name>");
    return data_path("reference/paper_scale/" + rest);
}

AnalysisGridRecord stored_grid(const json& maps, const std::string& where) {
    const json grid = maps.value("grid", json::object());
    const json origin = grid.value("origin_m", json::array());
    const json shape = grid.value("shape", json::array());
    if (origin.size() != 2 || shape.size() != 2 || !origin[0].is_number() ||
        !origin[1].is_number() || !shape[0].is_number_integer() || !shape[1].is_number_integer())
        throw InputError({where, 0, "grid"}, grid.dump(), "incomplete",
                         "origin_m [u, z'], spacing_m and shape [nu, nz]");
    AnalysisGridRecord g;
    g.section = "axisymmetric";
    g.origin_u = origin[0].get<double>();
    g.origin_z = origin[1].get<double>();
    g.spacing = number(grid, "spacing_m", where);
    g.nu = shape[0].get<int>();
    g.nz = shape[1].get<int>();
    g.v_z = values(maps, "v_z", where);
    if (g.nu < 1 || g.nz < 1 || !(g.spacing > 0.0) || g.v_z.size() != g.cells())
        throw InputError({where, 0, "v_z"}, fmt::format("{} values", g.v_z.size()),
                         fmt::format("does not fill the grid of {} x {}", g.nu, g.nz));
    return g;
}

// A stored boundary [[r, z'], ...] as two arrays.
void boundary(const json& zone, std::vector<double>& r, std::vector<double>& z) {
    for (const json& p : zone.value("boundary_rz_m", json::array()))
        if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number()) {
            r.push_back(p[0].get<double>());
            z.push_back(p[1].get<double>());
        }
}

// The key of the index's grains' definition in beta ("eps_0.1"); empty when it has none.
std::string eps_key(const json& run) {
    const json beta = run.value("beta", json::object());  // items() must not outlive it
    for (const auto& [key, value] : beta.items())
        if (key.rfind("eps_", 0) == 0) return key;
    return {};
}

}  // namespace

AxisymmetricImage render_paper_scale_map(const json& run, const fs::path& png) {
    const fs::path folder = stored_folder(run);
    const std::string maps_file = (folder / "maps.json").string();
    const std::string zone_file = (folder / "zone.json").string();
    const json maps = read_stored(maps_file), zones = read_stored(zone_file);
    const std::string name = run.value("name", folder.filename().string());

    // The cone frame of the maps: z' = z - tip_z, so the tip is at 0 and the free surface at z_p.
    SectionOverlays overlays;
    PlacedCone& cone = overlays.cone;
    cone.shape.half_angle = deg_to_rad(number(run, "theta_deg", "study.json paper_scale"));
    cone.shape.radius = number(run, "R_m", "study.json paper_scale");
    cone.shape.shaft_height = run.value("shaft_height_m", 0.0);
    const double z_p = number(run, "analysed_tip_depth_m", "study.json paper_scale");  // [m]
    const double d_mean = cone.shape.radius / number(run, "r_over_d", "study.json paper_scale");
    overlays.surface_z = z_p;
    const auto beta_pred = run.find("beta_pred_deg");
    if (beta_pred != run.end() && beta_pred->is_number()) {
        overlays.beta = deg_to_rad(beta_pred->get<double>());
        const PredictedSz p = predicted_sz(cone.shape, z_p, overlays.beta);
        overlays.predicted_sz =
            predicted_sz_outline(p.expected, p.base_radius, p.base_z, p.apex_z, 0.0);
    }
    const std::string eps = eps_key(run);
    const json by_eps = zones.value("by_eps", json::object());
    if (!eps.empty() && by_eps.contains(eps)) {
        std::vector<double> r, z;
        boundary(by_eps[eps], r, z);
        overlays.measured_sz = sz_outline(r, z, 0.0, kMaxSzEdgeD * d_mean);
        overlays.measured_sz_eps = by_eps[eps].value("eps", std::nan(""));
    }
    for (const auto& [key, label] :
         {std::pair{"half_jump", "half jump"}, std::pair{"shear_ridge", "shear ridge"}}) {
        const json z = zones.value(key, json());
        if (!z.is_object() || z.value("status", "") != "ok") continue;
        std::vector<double> r, zz;
        boundary(z, r, zz);
        const auto beta = z.find("beta_meas_deg");
        const std::string b = beta != z.end() && beta->is_number()
                                  ? fmt::format("beta = {:.1f} deg", beta->get<double>())
                                  : std::string("beta not fitted");
        overlays.field_zones.push_back({fmt::format("zone by the {}, {}{}", label, b,
                                                    z.value("zone", false) ? "" : " (no zone)"),
                                        field_zone_outline(r, zz, 0.0)});
    }

    const std::optional<AxisymmetricField> field =
        axisymmetric_field(stored_grid(maps, maps_file), 0.0);
    if (!field)
        throw InputError({maps_file, 0, "v_z"}, "", "no finite value", "the push's (r, z') map");
    AxisymmetricFigure fig;
    fig.title = fmt::format("Theta = {:.0f} deg, {}: v_z averaged over azimuth, z_p = {:.1f} mm",
                            rad_to_deg(cone.shape.half_angle), name, 1e3 * z_p);
    fig.scale_bar = scale_bar_length(cone.shape.radius);
    const double r_max = field->r0 + field->nr * field->dr;  // [m]
    fig.view = with_key_margins({-r_max, r_max, field->z0, field->z0 + field->nz * field->dz},
                                fig.width, fig.height, legend_rows(overlays));
    return render_axisymmetric_map(*field, overlays, fig, png);
}

}  // namespace conepen::render
