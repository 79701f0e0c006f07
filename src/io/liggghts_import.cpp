#include "io/liggghts_import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/bed_levels.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/liggghts_dump.hpp"
#include "io/liggghts_force.hpp"
#include "io/liggghts_text.hpp"

namespace conepen {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifestName = "conepen_deck.json";

// A value of the manifest, with errors that name the manifest and the key.
class ManifestReader {
  public:
    ManifestReader(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {}
    const nlohmann::json& at(const nlohmann::json& obj, const std::string& key,
                             const std::string& dotted) const {
        if (!obj.is_object() || !obj.contains(key))
            throw InputError({path_, 0, dotted}, "", "missing key in the deck manifest");
        return obj[key];
    }
    template <class T>
    T get(const std::string& key, const nlohmann::json* in = nullptr,
          const std::string& prefix = {}) const {
        const nlohmann::json& v = at(in ? *in : j_, key, prefix + key);
        try {
            return v.get<T>();
        } catch (const nlohmann::json::exception&) {
            throw InputError({path_, 0, prefix + key}, v.dump(), "wrong type in the deck manifest");
        }
    }
    // {"value": x, "units": u} with the expected unit.
    double quantity(const std::string& key, const std::string& units) const {
        const nlohmann::json& q = at(j_, key, key);
        const auto u = get<std::string>("units", &q, key + ".");
        if (u != units) throw InputError({path_, 0, key + ".units"}, u, "unexpected unit", units);
        const double v = get<double>("value", &q, key + ".");
        if (!std::isfinite(v)) throw InputError({path_, 0, key}, q.dump(), "not finite");
        return v;
    }
    const std::string& path() const { return path_; }
    const nlohmann::json& json() const { return j_; }

  private:
    const nlohmann::json& j_;
    std::string path_;
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path.string(), 0, ""}, "", "cannot open the file");
    return {std::istreambuf_iterator<char>(in), {}};
}

// "H:MM:SS" or "D-H:MM:SS" (LAMMPS's "Total wall time") in seconds; nullopt if malformed.
std::optional<double> parse_wall_time(std::string_view s) {
    double days = 0, h = 0, m = 0, sec = 0;
    std::string text(s);
    if (std::sscanf(text.c_str(), "%lf-%lf:%lf:%lf", &days, &h, &m, &sec) == 4)
        return ((days * 24 + h) * 60 + m) * 60 + sec;
    if (std::sscanf(text.c_str(), "%lf:%lf:%lf", &h, &m, &sec) == 3) return (h * 60 + m) * 60 + sec;
    return std::nullopt;
}

double mass_weighted_mean_z(const Frame& f) {
    double w = 0.0, wz = 0.0;  // equal density: mass ~ r^3
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double m = f.radius[i] * f.radius[i] * f.radius[i];
        w += m;
        wz += m * f.position[3 * i + 2];
    }
    return wz / w;
}

DumpSnapshot read_single_dump(const fs::path& path, double dt) {
    auto snaps = read_liggghts_dump(path.string(), {.dt = dt});
    if (snaps.size() != 1)
        throw InputError({path.string(), 0, ""}, fmt::format("{} timesteps", snaps.size()),
                         "the dump holds more than one timestep", "one timestep per dump file");
    return std::move(snaps.front());
}

// Ids of a dump sorted by the deck (`modify sort id`); the frames must hold the bed's grains.
void check_same_grains(const Frame& bed, const Frame& f, const std::string& file) {
    if (f.size() != bed.size())
        throw InputError({file, 0, ""}, fmt::format("{} grains", f.size()),
                         "the dump holds another number of grains than the bed dump (grains "
                         "lost from the domain?)",
                         fmt::format("{} grains", bed.size()));
    if (f.id != bed.id)
        throw InputError({file, 0, ""}, "", "the dump holds other grain ids than the bed dump",
                         "the bed's ids, sorted");
}

// The deck's depths are below its z_s (surface_z_deck); conepen's lie `shift` lower or higher.
Series series_from_trace(const ConeForceTrace& tr, const DeckManifest& m, double surface_z_deck,
                         double shift) {
    Series s;
    const std::size_t n = tr.size();
    const double per_step = m.speed * m.dt;  // [m]
    for (std::size_t i = 0; i < n; ++i) {
        const std::int64_t step = tr.step.empty() ? std::llround(tr.time[i] / m.dt) : tr.step[i];
        const double depth = per_step * step - m.start_gap;
        if (!tr.tip_depth.empty() && std::abs(tr.tip_depth[i] - depth) > 1e-9)
            throw InputError({m.path, 0, "speed"}, fmt::format("{:.12g} m", tr.tip_depth[i]),
                             fmt::format("the force file's tip depth at step {} does not follow "
                                         "from the manifest's speed, dt and gap",
                                         step),
                             fmt::format("{:.12g} m", depth));
        s.step.push_back(step);
        s.time.push_back(tr.time.empty() ? step * m.dt : tr.time[i]);
        s.tip_z.push_back(surface_z_deck - depth);
        s.tip_depth.push_back(depth + shift);
        s.force_x.push_back(tr.force_x[i]);
        s.force_y.push_back(tr.force_y[i]);
        s.force_z.push_back(tr.force_z[i]);
        s.kinetic_energy.push_back(tr.kinetic_energy.empty() ? std::nan("") : tr.kinetic_energy[i]);
        s.contact_count.push_back(tr.contacts.empty() ? -1 : tr.contacts[i]);
    }
    return s;
}

}  // namespace

DeckManifest read_deck_manifest(const std::string& deck_dir) {
    const fs::path path = fs::path(deck_dir) / kManifestName;
    if (!fs::is_directory(deck_dir))
        throw InputError({deck_dir, 0, ""}, deck_dir, "no such deck directory");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(slurp(path));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError({path.string(), 0, ""}, "", fmt::format("not JSON: {}", e.what()));
    }
    const ManifestReader r(j, path.string());
    DeckManifest m;
    m.path = path.string();
    if (r.get<std::string>("format") != "conepen-liggghts-deck" ||
        r.get<int>("format_version") != 1)
        throw InputError({m.path, 0, "format"}, j.value("format", std::string()),
                         "not a conepen LIGGGHTS deck manifest",
                         "format = conepen-liggghts-deck, format_version = 1");
    m.scene = r.get<std::string>("scene");
    m.kind = r.get<std::string>("kind");
    m.grains = r.get<std::int64_t>("grains");
    m.dt = r.quantity("dt", "s");
    m.ranks = r.get<int>("ranks");
    m.bed_file = r.get<std::string>("bed_file");
    // Absent in manifests written before decks could start from a given bed.
    m.given_bed = j.contains("given_bed") && r.get<bool>("given_bed");
    if (!(m.dt > 0.0)) throw InputError({m.path, 0, "dt"}, fmt::format("{:g}", m.dt), "dt <= 0");
    if (m.kind == "penetration") {
        m.speed = r.quantity("speed", "m/s");
        m.start_gap = r.quantity("start_gap", "m");
        m.penetration_steps = r.get<std::int64_t>("penetration_steps");
        m.force_every = r.get<int>("force_every");
        m.force_file = r.get<std::string>("force_file");
        if (!(m.speed > 0.0) || m.force_every < 1 || m.penetration_steps < 1)
            throw InputError({m.path, 0, "speed"}, "",
                             "speed, force_every and penetration_steps "
                             "must be positive");
    } else if (m.kind == "sandpile") {
        const auto& sp = r.at(j, "sandpile", "sandpile");
        const ManifestReader q(sp, m.path);
        m.base_grains = q.get<std::int64_t>("base_grains", nullptr, "sandpile.");
        m.base_density_factor = q.get<double>("base_density_factor", nullptr, "sandpile.");
        const auto length = [&](const char* key) {
            const double v = q.quantity(key, "m");
            if (!(v >= 0.0))
                throw InputError({m.path, 0, std::string("sandpile.") + key},
                                 fmt::format("{:g}", v), "negative length", ">= 0 m");
            return v;
        };
        m.base_z = length("base_z");
        m.axis_x = length("axis_x");
        m.axis_y = length("axis_y");
        m.box_width = length("box_width");
        if (m.base_grains < 1 || m.grains < 1 || !(m.box_width > 0.0))
            throw InputError({m.path, 0, "sandpile.base_grains"},
                             fmt::format("{} base grains, {} to pour, box {:g} m", m.base_grains,
                                         m.grains, m.box_width),
                             "a pile needs a base, grains and a box", ">= 1, >= 1, > 0 m");
    } else if (m.kind != "bed") {
        throw InputError({m.path, 0, "kind"}, m.kind, "unknown scene kind",
                         "penetration, bed, sandpile");
    }
    const auto& frames = r.at(j, "frames", "frames");
    if (!frames.is_array()) throw InputError({m.path, 0, "frames"}, "", "frames is not a list");
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string at = fmt::format("frames[{}].", k);
        DeckFrame f;
        f.step = r.get<std::int64_t>("step", &frames[k], at);
        f.file = r.get<std::string>("file", &frames[k], at);
        f.tip_depth = frames[k].contains("tip_depth") ? r.get<double>("tip_depth", &frames[k], at)
                                                      : std::nan("");
        if (!m.frames.empty() && f.step <= m.frames.back().step)
            throw InputError({m.path, 0, at + "step"}, std::to_string(f.step),
                             "frame steps do not increase");
        m.frames.push_back(f);
    }
    return m;
}

LiggghtsScreenLog read_liggghts_screen_log(const std::string& path) {
    LiggghtsScreenLog log;
    std::ifstream in(path, std::ios::binary);
    if (!in) return log;
    TextLines lines(in, path);
    std::string line;
    while (lines.next(line)) {
        if (log.version.empty() && line.rfind("LIGGGHTS (", 0) == 0) log.version = line;
        const auto w = split_whitespace(line);
        // conepen: settle ended at step N, KE per grain X J
        if (w.size() >= 11 && w[0] == "conepen:" && w[2] == "ended" && w[4] == "step") {
            std::string_view step = w[5];
            if (!step.empty() && step.back() == ',') step.remove_suffix(1);
            const auto s = parse_integer(step, lines, "step");
            if (w[1] == "settle") log.settle_end_step = s;
            if (w[1] == "relax") {
                log.relax_end_step = s;
                log.kinetic_energy_per_grain = parse_finite(w[9], lines, "KE per grain");
            }
        }
        // Loop time of T on P procs for S steps with N atoms
        if (w.size() >= 4 && w[0] == "Loop" && w[1] == "time" && w[2] == "of")
            log.loop_s += parse_finite(w[3], lines, "loop time");
        if (w.size() == 4 && w[0] == "Total" && w[1] == "wall" && w[2] == "time:") {
            const auto t = parse_wall_time(w[3]);
            if (!t) throw lines.error(std::string(w[3]), "wall time is not H:MM:SS");
            log.wall_s = log.wall_s.value_or(0.0) + *t;
        }
    }
    return log;
}

namespace {
// A dump's grains as core/bed_levels.hpp reads them.
struct GrainsOf {
    const Frame& f;
    std::size_t size() const { return f.size(); }
    double radius(std::size_t i) const { return f.radius[i]; }
    double x(std::size_t i) const { return f.position[3 * i]; }
    double y(std::size_t i) const { return f.position[3 * i + 1]; }
    double z(std::size_t i) const { return f.position[3 * i + 2]; }
};
}  // namespace

ScalarTable imported_bed_scalars(const Frame& bed, const Scene& scene, double surface_z_deck,
                                 const LiggghtsScreenLog& log, double dt) {
    const double w = scene.bed.width, dd = scene.bed.depth;
    double d = 0.0;  // number-mean diameter of the dump's grains [m]
    for (const double r : bed.radius) d += 2.0 * r / static_cast<double>(bed.size());
    const double ax = scene.cone_axis()[0], ay = scene.cone_axis()[1];
    const BedColumn column{w, dd, ax, ay, scene.bed.periodic_x, scene.bed.periodic_y};
    const BedLevels levels = measure_bed_levels(
        GrainsOf{bed}, column, d, scene.bed.packing_fraction, scene.intruder.shape.radius);
    ScalarTable t{{"grains", count_entry(static_cast<std::int64_t>(bed.size()))},
                  {"mean_diameter", {d, "m"}},
                  {"surface_z", {levels.surface_z, "m"}},
                  {"surface_z_deck", {surface_z_deck, "m"}},
                  {"psi_bulk", {levels.psi_bulk, "1"}},
                  {"axis_x", {ax, "m"}},
                  {"axis_y", {ay, "m"}}};
    if (log.settle_end_step) t["preparation_time"] = {*log.settle_end_step * dt, "s"};
    if (log.settle_end_step && log.relax_end_step)
        t["relaxation_time"] = {(*log.relax_end_step - *log.settle_end_step) * dt, "s"};
    if (log.kinetic_energy_per_grain)
        t["kinetic_energy_per_grain"] = {*log.kinetic_energy_per_grain, "J"};
    return t;
}

LiggghtsImportReport import_liggghts_run(const std::string& deck_dir,
                                         const LiggghtsImportInputs& in,
                                         const std::string& out_path) {
    const DeckManifest m = read_deck_manifest(deck_dir);
    const fs::path dir(deck_dir);
    const LiggghtsScreenLog log = read_liggghts_screen_log((dir / "screen.txt").string());
    const fs::path bed_path = dir / m.bed_file;
    const DumpSnapshot bed = read_single_dump(bed_path, m.dt);
    if (bed.frame.step != 0)
        throw InputError({bed_path.string(), 2, ""}, std::to_string(bed.frame.step),
                         "the bed dump is not at the penetration start", "timestep 0");
    if (bed.frame.size() == 0)  // no psi_bulk, z_s or mean diameter to measure
        throw InputError({bed_path.string(), 0, ""}, "0 grains", "the bed dump holds no grains",
                         "the settled bed's grains");
    const double z_mass = 2.0 * mass_weighted_mean_z(bed.frame);  // the deck's z_s = 2 <z>

    double surface_z_deck = z_mass;
    ConeForceTrace tr;
    if (m.kind == "penetration") {
        const fs::path force_path = dir / m.force_file;
        tr = read_liggghts_force(force_path.string());
        if (tr.size() == 0 || tr.tip_z.empty() || tr.tip_depth.empty())
            throw InputError({force_path.string(), 0, ""}, "",
                             "no samples, or no tip_z and tip_depth columns",
                             "the deck's force file");
        const std::int64_t last =
            tr.step.empty() ? std::llround(tr.time.back() / m.dt) : tr.step.back();
        if (last + m.force_every <= m.penetration_steps)
            throw InputError({force_path.string(), 0, ""}, fmt::format("last step {}", last),
                             "the force file ends early: the LIGGGHTS run did not finish",
                             fmt::format("samples up to step {}", m.penetration_steps));
        surface_z_deck = tr.tip_z.front() + tr.tip_depth.front();
        // The bed dump must be the bed the deck measured z_s on: 2 <z> printed with %.15g by the
        // deck, recomputed from %g positions (6 digits: <= 1e-7 m at 0.3 m, averaged down).
        if (!m.given_bed && std::abs(z_mass - surface_z_deck) > 1e-6)
            throw InputError({bed_path.string(), 0, ""}, fmt::format("2 <z> = {:.9g} m", z_mass),
                             "the bed dump is not the bed of this force file",
                             fmt::format("z_s = {:.9g} m from {}", surface_z_deck, m.force_file));
    }
    const ScalarTable bed_scalars =
        imported_bed_scalars(bed.frame, in.scene, surface_z_deck, log, m.dt);
    const double surface_z = bed_scalars.at("surface_z").value;
    // A given bed's deck placed the tip above conepen's z_s of those grains: measured again on
    // the bed dump (%g positions) it agrees to the dump's rounding.
    if (m.given_bed && m.kind == "penetration" && std::abs(surface_z - surface_z_deck) > 1e-6)
        throw InputError({bed_path.string(), 0, ""}, fmt::format("z_s = {:.9g} m", surface_z),
                         "the bed dump is not the given bed the deck was written for",
                         fmt::format("z_s = {:.9g} m from {}", surface_z_deck, m.force_file));
    // Depths below conepen's surface: tip_depth = z_s - tip_z, as in conepen's own runs.
    const double shift = surface_z - surface_z_deck;  // [m]
    Series series;
    if (m.kind == "penetration") series = series_from_trace(tr, m, surface_z_deck, shift);

    LiggghtsImportReport rep;
    rep.grains = static_cast<std::int64_t>(bed.frame.size());
    rep.samples = series.size();
    rep.surface_z = surface_z;
    rep.surface_z_deck = surface_z_deck;
    rep.psi_bulk = bed_scalars.at("psi_bulk").value;

    const fs::path out(out_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    auto w = std::make_unique<RunWriter>(out_path);  // in memory until finish()
    {
        w->write_scene(in.scene.resolved_toml, in.scene.resolved_toml, in.scene_scalars);
        w->write_group_scalars("bed", bed_scalars);
        w->write_series(series);
        for (const DeckFrame& f : m.frames) {
            const fs::path p = dir / f.file;
            DumpSnapshot snap = f.file == m.bed_file ? bed : read_single_dump(p, m.dt);
            if (snap.frame.step != f.step)
                throw InputError({p.string(), 2, ""}, std::to_string(snap.frame.step),
                                 "the dump's timestep is not the manifest's",
                                 std::to_string(f.step));
            check_same_grains(bed.frame, snap.frame, p.string());
            if (m.kind == "penetration") {
                snap.frame.tip_z = surface_z_deck + m.start_gap - m.speed * m.dt * f.step;
                snap.frame.tip_depth = surface_z - snap.frame.tip_z;
            }
            w->write_frame(snap.frame);
            ++rep.frames;
        }
        w->write_provenance(in.provenance);
        w->finish();
    }
    return rep;
}

}  // namespace conepen
