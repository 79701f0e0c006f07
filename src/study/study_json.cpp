#include "study/study_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/config.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/json_schema.hpp"
#include "core/machine_info.hpp"
#include "core/path_inside.hpp"
#include "core/scene.hpp"
#include "core/units.hpp"
#include "core/version.hpp"
#include "io/run_file.hpp"
#include "models/k_phi.hpp"
#include "models/tip_shape_factor.hpp"
#include "study/run_options.hpp"
#include "study/run_summary.hpp"
#include "study/sandpile_summary.hpp"

namespace conepen::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The keys every run of the index holds, null where its summary lacks them: the required keys
// of a run in the contract, data/schema/study.schema.json.
const std::vector<std::string>& run_keys() {
    static const std::vector<std::string> keys =
        schema_at(load_json_schema(data_path("schema/study.schema.json")), "#/$defs/run")
            .at("required")
            .get<std::vector<std::string>>();
    return keys;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(); }

json null_if_empty(const std::string& s) { return s.empty() ? json() : json(s); }

json read_json(const fs::path& p) {
    std::ifstream in(p);
    json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded())
        throw InputError({p.string(), 0, ""}, "", "not valid JSON", "a JSON document");
    return j;
}

// data/reference/<file> when it exists, as the contract's object (its "command" kept: the
// report ignores keys it does not name); null otherwise.
json reference_object(const std::string& file) {
    const fs::path p = data_path("reference/" + file);
    if (!fs::is_regular_file(p)) return json();
    json j = read_json(p);
    if (!j.is_object() || !j.contains("command") || !j["command"].is_string())
        throw InputError({p.string(), 0, "command"}, "", "missing or not a string",
                         "the contract's object plus a \"command\" string that regenerates it");
    return j;
}

// Table 1 of one material from a run file's /scene scalars: the values the run simulated
// (diameters after the fidelity's grain scale, E after its softening).
json material_entry(const std::string& name, const std::string& run_path, const json* sandpile) {
    const RunReader r(run_path);
    const auto value = [&](const std::string& key) {
        return r.has_scalar("scene", "material/" + key)
                   ? number(r.scalar("scene", "material/" + key))
                   : json();
    };
    json m;
    m["name"] = name;
    m["friction_grain_grain"] = value("friction_grain_grain");
    m["friction_object_grain"] = value("friction_object_grain");
    m["rolling_chi"] = value("rolling_chi");
    m["restitution"] = value("restitution");
    m["youngs_modulus_Pa"] = value("youngs_modulus");
    m["poisson_ratio"] = value("poisson_ratio");
    m["density_kg_m3"] = value("density");
    // The material's own time step, for studies whose E differs by material (one dt each).
    m["dt_s"] =
        r.has_scalar("scene", "numerics/dt") ? number(r.scalar("scene", "numerics/dt")) : json();
    json d = json::array(), ratio = json::array();
    for (int k = 0; r.has_scalar("scene", fmt::format("material/diameter_{}", k)); ++k) {
        d.push_back(r.scalar("scene", fmt::format("material/diameter_{}", k)));
        ratio.push_back(value(fmt::format("number_ratio_{}", k)));
    }
    m["diameters_m"] = d;
    m["number_ratio"] = ratio;
    m["phi_measured_deg"] = sandpile ? sandpile->value("phi_measured_deg", json()) : json();
    m["phi_measured_se_deg"] = sandpile ? sandpile->value("phi_measured_se_deg", json()) : json();
    if (!r.has_scalar("scene", "material/repose_angle_paper")) {
        m["phi_paper_deg"] = m["K_phi"] = m["beta_pred_deg"] = json();
        m["K_phi_label"] = "not evaluated: the material gives no phi";
        return m;
    }
    const double phi = r.scalar("scene", "material/repose_angle_paper");  // [rad]
    MaterialSpec spec;  // for a K_phi_override of the run's scene
    try {
        spec = load_scene_string(r.resolved_toml(), run_path + ":/scene/resolved_toml").material;
    } catch (const std::exception&) {
        // A run imported from another engine: K_phi from phi.
    }
    const models::KphiChoice k = models::choose_k_phi(spec, phi);
    m["phi_paper_deg"] = rad_to_deg(phi);
    m["K_phi"] = number(k.K_phi);
    m["K_phi_label"] = std::string(models::k_phi_source_label(k.source));
    m["beta_pred_deg"] = rad_to_deg(models::stagnant_zone_half_angle(phi));
    return m;
}

// One value shared by every run (within 1e-9 relative), else null and a note of the range.
json shared_scalar(const std::vector<IndexedRun>& runs, const std::string& key,
                   const std::string& what, std::string& notes) {
    double lo = INFINITY, hi = -INFINITY;
    for (const IndexedRun& run : runs) {
        const RunReader r(run.run_path);
        if (!r.has_scalar("scene", key)) continue;
        lo = std::min(lo, r.scalar("scene", key));
        hi = std::max(hi, r.scalar("scene", key));
    }
    if (!(lo <= hi)) return json();
    if (hi - lo <= 1e-9 * std::abs(hi)) return lo;
    // A sentence of its own after the study's notes, which may not end in a full stop.
    const char* sep = notes.empty() ? "" : notes.back() == '.' ? " " : ". ";
    notes += fmt::format("{}{} differs between the runs: {:.4g} to {:.4g}.", sep, what, lo, hi);
    return json();
}

// The runs' boxes: "W x D mm periodic, bed H mm high", and where the cones have boxes of
// their own (a study's min_box_over_2R), each box followed by the cones in it.
std::string domain_entry(const std::vector<IndexedRun>& runs) {
    std::vector<std::pair<std::string, std::vector<std::string>>> boxes;  // in run order
    for (const IndexedRun& run : runs) {
        const RunReader r(run.run_path);
        if (!r.has_scalar("scene", "bed/width") || !r.has_scalar("scene", "bed/depth") ||
            !r.has_scalar("scene", "bed/height"))
            continue;
        const auto mm = [&](const char* key) { return 1e3 * r.scalar("scene", key); };
        const std::string box = fmt::format("{:.4g} x {:.4g} mm periodic, bed {:.4g} mm high",
                                            mm("bed/width"), mm("bed/depth"), mm("bed/height"));
        const json& c = run.summary.contains("cone") ? run.summary["cone"] : json();
        const std::string cone = c.is_string() ? c.get<std::string>() : std::string();
        auto it =
            std::find_if(boxes.begin(), boxes.end(), [&](const auto& b) { return b.first == box; });
        if (it == boxes.end()) it = boxes.insert(boxes.end(), {box, {}});
        if (!cone.empty() &&
            std::find(it->second.begin(), it->second.end(), cone) == it->second.end())
            it->second.push_back(cone);
    }
    if (boxes.empty()) return "—";
    if (boxes.size() == 1) return boxes.front().first;
    std::string out;
    for (const auto& [box, cones] : boxes) {
        std::string names;
        for (const std::string& c : cones) names += (names.empty() ? "" : ", ") + c;
        out += fmt::format("{}{} ({})", out.empty() ? "" : "; ", box, names);
    }
    return out;
}

json fidelity_entry(const StudyIndexSource& s) {
    json f;
    std::string notes = s.fidelity_notes;
    f["name"] = s.fidelity_name;
    std::vector<IndexedRun> all = s.runs;
    all.insert(all.end(), s.sandpiles.begin(), s.sandpiles.end());
    f["grain_scale"] = shared_scalar(all, "bed/grain_scale", "The grain scale", notes);
    f["youngs_modulus_Pa"] =
        shared_scalar(all, "material/youngs_modulus", "Young's modulus [Pa]", notes);
    f["dt_s"] = shared_scalar(all, "numerics/dt", "The time step [s]", notes);
    f["domain"] = domain_entry(s.runs);
    f["notes"] = notes;
    return f;
}

// The provenance of the index: this build and machine, and the threads the runs used.
json provenance_entry(const StudyIndexSource& s) {
    int threads = 0;
    for (const IndexedRun& run : s.runs)
        threads = std::max(threads, RunReader(run.run_path).provenance().threads);
    return {{"conepen_version", kVersion},
            {"git_commit", kGitCommit},
            {"compiler", kCompiler},
            {"host", null_if_empty(host_name())},
            {"cpu", null_if_empty(cpu_model())},
            {"threads", threads > 0 ? json(threads) : json()},
            {"date", utc_timestamp()},
            {"wall_s", s.wall_s}};
}

json with_path(const IndexedRun& run, const std::string& study_dir) {
    json j = run.summary;
    j["run"] = run.name;
    j["path"] = fs::path(run.run_path).lexically_relative(study_dir).generic_string();
    return j;
}

// The scene's kind, material name and cone name from a run file's resolved scene.
struct SceneNames {
    std::string kind = "penetration", material = "unknown", cone;
};
SceneNames scene_names(const RunReader& r) {
    SceneNames n;
    try {
        const ConfigTable t = ConfigTable::load_string(r.resolved_toml(), r.path());
        n.kind = t.string_or("kind", "penetration");
        if (auto m = t.optional_table("material")) n.material = m->string_or("name", n.material);
        if (auto c = t.optional_table("intruder")) n.cone = c->string_or("name", "");
    } catch (const std::exception&) {
        // No scene of conepen's: the defaults.
    }
    return n;
}

}  // namespace

std::string force_depth_figure_name(const std::string& material) {
    std::string safe = material;
    for (char& c : safe)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
    return "force_depth_" + safe + ".json";
}

json study_index(const StudyIndexSource& s) {
    json j;
    j["name"] = s.name;
    j["description"] = s.description;
    j["created"] = utc_timestamp();
    j["provenance"] = provenance_entry(s);

    std::map<std::string, const json*> sandpile_of;
    for (const IndexedRun& p : s.sandpiles)
        if (p.summary.contains("material") && p.summary["material"].is_string())
            sandpile_of[p.summary["material"].get<std::string>()] = &p.summary;
    // Materials and cones in the order the runs first name them, then materials with only a
    // sandpile.
    json materials = json::array(), cones = json::array();
    std::set<std::string> seen_m, seen_c;
    const auto add_material = [&](const std::string& name, const std::string& path) {
        if (!seen_m.insert(name).second) return;
        const auto it = sandpile_of.find(name);
        materials.push_back(
            material_entry(name, path, it == sandpile_of.end() ? nullptr : it->second));
    };
    json runs = json::array();
    for (const IndexedRun& run : s.runs) {
        json r = with_path(run, s.study_dir);
        for (const std::string& key : run_keys())
            if (!r.contains(key)) r[key] = nullptr;
        const std::string material =
            r["material"].is_string() ? r["material"].get<std::string>() : "unknown";
        const std::string cone = r["cone"].is_string() ? r["cone"].get<std::string>() : "cone";
        r["material"] = material;
        r["cone"] = cone;
        add_material(material, run.run_path);
        if (seen_c.insert(cone).second)
            cones.push_back({{"name", cone}, {"theta_deg", r["theta_deg"]}, {"R_m", r["R_m"]}});
        runs.push_back(std::move(r));
    }
    json sandpiles = json::array();
    for (const IndexedRun& p : s.sandpiles) {
        sandpiles.push_back(with_path(p, s.study_dir));
        if (p.summary.contains("material") && p.summary["material"].is_string())
            add_material(p.summary["material"].get<std::string>(), p.run_path);
    }
    j["materials"] = materials;
    j["cones"] = cones;
    j["fidelity"] = fidelity_entry(s);
    j["runs"] = runs;
    j["failed_runs"] = nlohmann::json(s.failed);
    j["sandpiles"] = sandpiles;
    j["speed_error"] = reference_object("speed_error.json");
    if (j["speed_error"].is_object()) j["speed_error"]["figure"] = nullptr;
    j["figures"] = {{"force_depth", json::object()},
                    {"deviation", nullptr},
                    {"sandpiles", nullptr},
                    {"sections", json::object()},
                    {"axisymmetric", json::object()},
                    {"bed_view", json::object()},
                    {"run_force_depth", json::object()}};
    j["bench"] = reference_object("bench.json");
    j["sz_ladder"] = reference_object("sz/results.json");
    j["equivalence"] = reference_object("equivalence/results.json");
    if (j["equivalence"].is_object()) j["equivalence"]["figure"] = nullptr;
    j["paper_scale"] = reference_object("paper_scale/index.json");
    if (j["paper_scale"].is_object()) {
        j["paper_scale"]["figure"] = nullptr;
        j["paper_scale"]["maps"] = json::object();
        j["paper_scale"]["beta_figure"] = nullptr;
        j["paper_scale"]["deviation_figure"] = nullptr;
    }
    j["box_series"] = reference_object("box_series/results.json");
    j["piles"] = reference_object("piles/results.json");
    if (j["piles"].is_object()) j["piles"]["figure"] = nullptr;
    return j;
}

StudyIndexSource study_index_of_folder(const std::string& dir) {
    StudyIndexSource s;
    s.study_dir = dir;
    s.name = fs::absolute(dir).lexically_normal().filename().string();
    if (s.name.empty())
        s.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    s.description = "The runs of a folder that no study file made, indexed from their run files.";
    s.fidelity_name = "as run";
    s.fidelity_notes = "Indexed from the run files: each run's scene gives its own settings.";
    std::vector<fs::path> folders;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory() && fs::exists(e.path() / "run.h5")) folders.push_back(e.path());
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
        const std::string run_path = (folder / "run.h5").string(),
                          name = folder.filename().string();
        const RunReader r(run_path);
        const SceneNames names = scene_names(r);
        json summary = fs::exists(folder / "summary.json") ? read_json(folder / "summary.json")
                                                           : json::object();
        if (!summary.is_object()) summary = json::object();
        if (r.has_scalar("scene", "intruder/half_angle")) {
            const std::string cone =
                names.cone.empty()
                    ? fmt::format("cone{:.0f}",
                                  rad_to_deg(r.scalar("scene", "intruder/half_angle")))
                    : names.cone;
            // summary.json of `conepen analyze` holds only the analysis: the rest from the run.
            const json fresh = run_summary(run_path, name, names.material, cone);
            for (auto& [key, value] : fresh.items())
                if (!summary.contains(key)) summary[key] = value;
            s.runs.push_back({name, run_path, summary});
        } else if (names.kind == "sandpile") {
            if (!summary.contains("phi_measured_deg"))
                summary = sandpile_summary(run_path, name, names.material);
            s.sandpiles.push_back({name, run_path, summary});
        }
    }
    if (s.runs.empty() && s.sandpiles.empty())
        throw InputError({dir, 0, ""}, "", "no <run>/run.h5 of a penetration or sandpile run here",
                         "a study folder, or a folder of <run>/run.h5");
    return s;
}

void attach_figures_on_disk(const std::string& dir, json& index) {
    index["figures"] = figures_on_disk(dir, index);
    for (const char* key : {"speed_error", "equivalence", "paper_scale", "piles"}) {
        const std::string chart = std::string("figures/") + key + ".json";
        if (index.contains(key) && index[key].is_object())
            index[key]["figure"] =
                fs::is_regular_file(fs::path(dir) / chart) ? json(chart) : json();
    }
    // Fig. 5 of each push at the paper's scale (render/paper_scale_maps.hpp).
    if (index.contains("paper_scale") && index["paper_scale"].is_object()) {
        json maps = json::object();
        for (const json& r : index["paper_scale"].value("runs", json::array())) {
            const std::string name = r.value("name", "");
            const std::string png = "figures/paper_scale/" + name + ".png";
            if (!name.empty() && fs::is_regular_file(fs::path(dir) / png)) maps[name] = png;
        }
        index["paper_scale"]["maps"] = maps;
        for (const auto& [key, chart] :
             {std::pair{"beta_figure", "figures/paper_scale_beta.json"},
              std::pair{"deviation_figure", "figures/paper_scale_deviation.json"}})
            index["paper_scale"][key] =
                fs::is_regular_file(fs::path(dir) / chart) ? json(chart) : json();
    }
}

json load_or_build_study_index(const std::string& dir, bool write) {
    const fs::path file = fs::path(dir) / "study.json";
    if (fs::exists(file)) {
        json j = read_json(file);
        if (!j.is_object())
            throw InputError({file.string(), 0, ""}, "", "not a JSON object", "a study index");
        return j;
    }
    json j = study_index(study_index_of_folder(dir));
    attach_figures_on_disk(dir, j);
    if (!write) return j;
    write_json_file(file.string(), j);
    fmt::print(stderr, "conepen: wrote {} (an index of the {} runs in {})\n", file.string(),
               j["runs"].size() + j["sandpiles"].size(), dir);
    return j;
}

json figures_on_disk(const std::string& dir, const json& index) {
    const fs::path root(dir);
    const auto existing = [&](const fs::path& relative) {
        return fs::is_regular_file(root / relative) ? json(relative.generic_string()) : json();
    };
    json f = {{"force_depth", json::object()},
              {"deviation", existing("figures/deviation.json")},
              {"sandpiles", existing("figures/sandpiles.json")},
              {"sections", json::object()},
              {"axisymmetric", json::object()},
              {"bed_view", json::object()},
              {"run_force_depth", json::object()}};
    for (const json& m : index.value("materials", json::array())) {
        const std::string name = m.value("name", "");
        const json p = existing(fs::path("figures") / force_depth_figure_name(name));
        if (!p.is_null()) f["force_depth"][name] = p;
    }
    for (const json& r : index.value("runs", json::array())) {
        const std::string name = r.value("run", "");
        const std::string rel = r.value("path", name + "/run.h5");
        const fs::path run_path =
            path_inside(root, rel, (root / "study.json").string(), "runs[].path");
        const fs::path folder = run_path.lexically_relative(root).parent_path();
        for (const auto& [group, file] : {std::pair{"sections", "section.png"},
                                          {"axisymmetric", "axisymmetric.png"},
                                          {"bed_view", "bed_view.png"},
                                          {"run_force_depth", "force_depth.json"}}) {
            const json p = existing(folder / file);
            if (!p.is_null()) f[group][name] = p;
        }
    }
    return f;
}

}  // namespace conepen::study
