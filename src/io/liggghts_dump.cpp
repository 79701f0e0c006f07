#include "io/liggghts_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <unordered_set>

#include "io/liggghts_text.hpp"

namespace conepen {

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// Column indices of the quantities a Frame needs, resolved from the ATOMS line.
struct Columns {
    int id = -1, type = -1, radius = -1;
    bool diameter = false;
    std::array<int, 3> pos{-1, -1, -1}, vel{-1, -1, -1}, omega{-1, -1, -1};
    bool scaled = false, has_vel = true, has_omega = true;
    std::size_t count = 0;
};

Columns resolve_columns(const std::vector<std::string_view>& names, const TextLines& lines,
                        bool require_motion) {
    std::map<std::string_view, int> at;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!at.emplace(names[i], static_cast<int>(i)).second)
            throw lines.error(std::string(names[i]), "column appears twice in ITEM: ATOMS");
    }
    const auto find = [&](std::string_view n) {
        const auto it = at.find(n);
        return it == at.end() ? -1 : it->second;
    };
    Columns c;
    c.count = names.size();
    std::vector<std::string> missing;
    // Index of the first alternative present, -1 (and noted as missing) if none is.
    const auto need = [&](int& slot, const std::vector<std::string>& alternatives) {
        for (std::size_t i = 0; i < alternatives.size(); ++i)
            if ((slot = find(alternatives[i])) >= 0) return static_cast<int>(i);
        missing.push_back(alternatives.front());
        return -1;
    };
    need(c.id, {"id"});
    c.type = find("type");
    c.diameter = need(c.radius, {"radius", "diameter"}) == 1;
    const char* axes = "xyz";
    // Prefer wrapped, then unwrapped, then scaled positions (scaled only as a complete set).
    int scaled = 0;
    for (int k = 0; k < 3; ++k) {
        const std::string x(1, axes[k]);
        scaled += need(c.pos[k], {x, x + "u", x + "s"}) == 2;
        if (require_motion) {
            need(c.vel[k], {"v" + x});
            need(c.omega[k], {"omega" + x});
        } else {
            c.vel[k] = find("v" + x);
            c.omega[k] = find("omega" + x);
        }
    }
    // Without require_motion a set of three is there whole or not at all.
    const auto whole = [&](const std::array<int, 3>& set, const char* names, bool& has) {
        const int present = (set[0] >= 0) + (set[1] >= 0) + (set[2] >= 0);
        if (present != 0 && present != 3)
            throw lines.error("", fmt::format("ITEM: ATOMS has only part of {}", names),
                              fmt::format("all of {} or none", names));
        has = present == 3;
    };
    whole(c.vel, "vx vy vz", c.has_vel);
    whole(c.omega, "omegax omegay omegaz", c.has_omega);
    if (scaled != 0 && scaled != 3)
        throw lines.error("", "mixed scaled and unscaled position columns in ITEM: ATOMS",
                          "x y z, xu yu zu or xs ys zs");
    c.scaled = scaled == 3;
    if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        throw lines.error(list, "ITEM: ATOMS lacks required column(s)",
                          "id, radius|diameter, x|xu|xs y z, vx vy vz, omegax omegay omegaz");
    }
    return c;
}

void read_box(TextLines& lines, std::string_view item, DumpBox& box,
              std::array<double, 3>& resolution) {
    const auto words = split_whitespace(item.substr(std::string_view("ITEM: BOX BOUNDS").size()));
    std::size_t w = 0;
    if (words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz") {
        box.triclinic = true;
        w = 3;
    }
    for (int k = 0; k < 3 && w + k < words.size(); ++k) box.boundary[k] = std::string(words[w + k]);
    std::string line;
    double tilt[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
        if (!lines.next(line))
            throw lines.error_at(lines.line() + 1, "", "file ends inside BOX BOUNDS (truncated)");
        const auto t = split_whitespace(line);
        const std::size_t want = box.triclinic ? 3 : 2;
        if (t.size() != want)
            throw lines.error(
                line, fmt::format("box bounds line has {} values", t.size()),
                fmt::format("{} numbers (lo hi{})", want, box.triclinic ? " tilt" : ""));
        box.lo[k] = parse_finite(t[0], lines, "box bound");
        box.hi[k] = parse_finite(t[1], lines, "box bound");
        // LAMMPS and LIGGGHTS write bounds with %g at least ("-0.015" is -0.0150000).
        resolution[k] =
            print_resolution(std::max(std::abs(box.lo[k]), std::abs(box.hi[k])),
                             std::max({6, significant_digits(t[0]), significant_digits(t[1])}));
        if (box.triclinic) tilt[k] = parse_finite(t[2], lines, "tilt factor");
        if (!(box.hi[k] > box.lo[k]))
            throw lines.error(line, "box upper bound is not above the lower bound");
    }
    box.xy = tilt[0];
    box.xz = tilt[1];
    box.yz = tilt[2];
}

// Scaled coordinates to box coordinates (LAMMPS Howto triclinic: bounds written are the
// bounding box, from which the tilted cell's own lo/hi follow).
std::array<double, 3> unscale(const DumpBox& b, const std::array<double, 3>& s) {
    double xlo = b.lo[0], xhi = b.hi[0], ylo = b.lo[1], yhi = b.hi[1];
    if (b.triclinic) {
        xlo -= std::min({0.0, b.xy, b.xz, b.xy + b.xz});
        xhi -= std::max({0.0, b.xy, b.xz, b.xy + b.xz});
        ylo -= std::min(0.0, b.yz);
        yhi -= std::max(0.0, b.yz);
    }
    const double lx = xhi - xlo, ly = yhi - ylo, lz = b.hi[2] - b.lo[2];
    return {xlo + s[0] * lx + s[1] * b.xy + s[2] * b.xz, ylo + s[1] * ly + s[2] * b.yz,
            b.lo[2] + s[2] * lz};
}

}  // namespace

std::vector<DumpSnapshot> parse_liggghts_dump(std::istream& in, const std::string& name,
                                              const DumpReadOptions& options) {
    TextLines lines(in, name);
    std::vector<DumpSnapshot> out;
    std::string line;
    std::optional<std::string> pending;  // an ITEM line read ahead
    const auto next_nonblank = [&](std::string& l) {
        if (pending) {
            l = *pending;
            pending.reset();
            return true;
        }
        while (lines.next(l))
            if (!is_blank(l)) return true;
        return false;
    };
    const auto value_line = [&](const char* what) {
        if (!lines.next(line))
            throw lines.error_at(lines.line() + 1, "",
                                 fmt::format("file ends before the {} value (truncated)", what));
        const auto t = split_whitespace(line);
        if (t.size() != 1) throw lines.error(line, fmt::format("expected one {} value", what));
        return t[0];
    };

    while (next_nonblank(line)) {
        DumpSnapshot snap;
        Frame& f = snap.frame;
        if (split_whitespace(line) != std::vector<std::string_view>{"ITEM:", "TIMESTEP"})
            throw lines.error(line, "expected 'ITEM: TIMESTEP'");
        f.step = parse_integer(value_line("timestep"), lines, "timestep");
        f.time = std::isfinite(options.dt) ? f.step * options.dt : std::nan("");
        std::optional<std::int64_t> n_atoms;
        bool have_box = false;
        for (;;) {
            if (!next_nonblank(line))
                throw lines.error_at(lines.line() + 1, "",
                                     "file ends before ITEM: ATOMS (truncated)");
            const std::string_view item(line);
            const auto words = split_whitespace(item);
            if (words.size() == 2 && words[0] == "ITEM:" && words[1] == "TIME") {
                f.time = parse_finite(value_line("time"), lines, "time");
            } else if (starts_with(item, "ITEM: UNITS")) {
                value_line("units");
            } else if (starts_with(item, "ITEM: NUMBER OF ATOMS")) {
                n_atoms = parse_integer(value_line("atom count"), lines, "atom count");
                if (*n_atoms < 0) throw lines.error(line, "negative atom count");
            } else if (starts_with(item, "ITEM: BOX BOUNDS")) {
                read_box(lines, item, snap.box, snap.box_resolution);
                have_box = true;
            } else if (starts_with(item, "ITEM: ATOMS")) {
                break;
            } else {
                throw lines.error(line, "unexpected line in the dump header",
                                  "ITEM: TIME, UNITS, NUMBER OF ATOMS, BOX BOUNDS or ATOMS");
            }
        }
        if (!n_atoms) throw lines.error(line, "ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
        if (!have_box) throw lines.error(line, "ITEM: ATOMS before ITEM: BOX BOUNDS");
        const int atoms_line = lines.line();
        const auto names = split_whitespace(std::string_view(line).substr(11));
        const Columns c = resolve_columns(names, lines, options.require_motion);
        snap.has_velocity = c.has_vel;
        snap.has_angular_velocity = c.has_omega;

        const auto n = static_cast<std::size_t>(*n_atoms);
        // Reserve no more than a million atoms up front: the count is the file's claim, and a
        // corrupt one (9e18) must end in "truncated", not in a failed allocation.
        const std::size_t n_reserve = std::min<std::size_t>(n, 1u << 20);
        f.id.reserve(n_reserve);
        f.radius.reserve(n_reserve);
        f.position.reserve(3 * n_reserve);
        f.velocity.reserve(3 * n_reserve);
        f.angular_velocity.reserve(3 * n_reserve);
        std::unordered_set<std::int64_t> seen;
        int digits = 0;  // the most significant digits of a position or radius token
        double position_max = 0, radius_max = 0;  // as written (scaled: in box units) [m]
        for (std::size_t a = 0; a < n; ++a) {
            bool got = false;
            while ((got = lines.next(line)) && is_blank(line)) {
            }
            if (!got || starts_with(line, "ITEM:"))
                throw lines.error_at(got ? lines.line() : lines.line() + 1, "",
                                     fmt::format("only {} of {} atom lines follow ITEM: ATOMS "
                                                 "at line {} (truncated or wrong count)",
                                                 a, n, atoms_line));
            const auto t = split_whitespace(line);
            if (t.size() != c.count)
                throw lines.error(line, fmt::format("atom line has {} values", t.size()),
                                  fmt::format("{} (the ITEM: ATOMS columns)", c.count));
            const auto id = parse_integer(t[c.id], lines, "id");
            if (!seen.insert(id).second)
                throw lines.error(std::string(t[c.id]), "duplicate atom id");
            f.id.push_back(id);
            snap.line.push_back(lines.line());
            snap.type.push_back(
                c.type >= 0 ? static_cast<int>(parse_integer(t[c.type], lines, "type")) : 1);
            const double r = parse_finite(t[c.radius], lines, c.diameter ? "diameter" : "radius");
            const double radius = c.diameter ? 0.5 * r : r;  // 0.5 * 4.9e-324 rounds to 0
            if (!(radius > 0.0))
                throw lines.error(std::string(t[c.radius]), "grain size must be > 0");
            f.radius.push_back(radius);
            digits = std::max(digits, significant_digits(t[c.radius]));
            radius_max = std::max(radius_max, r);  // as written: a diameter's error is halved
            std::array<double, 3> p{}, v{}, w{};
            for (int k = 0; k < 3; ++k) {
                p[k] = parse_finite(t[c.pos[k]], lines, "position");
                if (c.has_vel) v[k] = parse_finite(t[c.vel[k]], lines, "velocity");
                if (c.has_omega) w[k] = parse_finite(t[c.omega[k]], lines, "angular velocity");
                digits = std::max(digits, significant_digits(t[c.pos[k]]));
                position_max = std::max(position_max, std::abs(p[k]));
            }
            if (c.scaled) {
                p = unscale(snap.box, p);
                // Finite scaled coordinates and bounds can still overflow (xs = 1e300).
                for (int k = 0; k < 3; ++k)
                    if (!std::isfinite(p[k]))
                        throw lines.error(std::string(t[c.pos[k]]),
                                          "scaled position is not finite in box units",
                                          "scaled coordinates whose position is finite");
            }
            f.position.insert(f.position.end(), p.begin(), p.end());
            if (c.has_vel) f.velocity.insert(f.velocity.end(), v.begin(), v.end());
            if (c.has_omega)
                f.angular_velocity.insert(f.angular_velocity.end(), w.begin(), w.end());
        }
        double span = 1.0;  // a scaled coordinate's error grows with the box
        if (c.scaled)
            for (int k = 0; k < 3; ++k) span = std::max(span, snap.box.hi[k] - snap.box.lo[k]);
        snap.position_resolution = span * print_resolution(position_max, digits);
        snap.radius_resolution = (c.diameter ? 0.5 : 1.0) * print_resolution(radius_max, digits);
        // The next non-blank line must start a new timestep: anything else is a surplus atom.
        std::string after;
        if (next_nonblank(after)) {
            if (!starts_with(after, "ITEM:"))
                throw lines.error(after,
                                  fmt::format("more atom lines than NUMBER OF ATOMS = {}", n));
            pending = after;
        }
        out.push_back(std::move(snap));
    }
    if (out.empty()) throw lines.error_at(1, "", "no timestep in the dump (empty file)");
    return out;
}

std::vector<DumpSnapshot> read_liggghts_dump(const std::string& path,
                                             const DumpReadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path, 0, ""}, "", "cannot open the dump file");
    return parse_liggghts_dump(in, path, options);
}

}  // namespace conepen
