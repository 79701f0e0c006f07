#include "io/liggghts_force.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>

#include "io/liggghts_text.hpp"

namespace conepen {

namespace {

constexpr std::array<const char*, 9> kQuantities = {"step",  "time",      "fx", "fy",      "fz",
                                                    "tip_z", "tip_depth", "ke", "contacts"};

bool is_comment(std::string_view line) {
    const auto k = line.find_first_not_of(" \t");
    return k != std::string_view::npos && line[k] == '#';
}

// The words of a `#` line after the `#` ("# a b" and "#a b" alike).
std::vector<std::string> header_words(std::string_view line) {
    std::vector<std::string> out;
    for (auto w : split_whitespace(line)) {
        if (out.empty() && w.front() == '#') {
            w.remove_prefix(1);
            if (w.empty()) continue;
        }
        out.emplace_back(w);
    }
    return out;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The header name a quantity goes by without a map.
bool is_alias(const std::string& quantity, const std::string& name) {
    const std::string n = lower(name);
    if (quantity == "step") return n == "step" || n == "timestep" || n == "v_step";
    if (quantity == "time") return n == "time" || n == "v_time";
    if (quantity == "fx" || quantity == "fy" || quantity == "fz")
        return n == quantity || n == "v_" + quantity;
    return name == quantity;
}

struct Header {
    std::vector<std::string> names;
    int line = 0;  // 0: none
};

}  // namespace

ForceColumns parse_force_columns(const std::string& text, const std::string& option) {
    ForceColumns out;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string item = text.substr(at, comma - at);
        const std::size_t eq = item.find('=');
        const std::string q = item.substr(0, eq);
        if (eq == std::string::npos || eq + 1 == item.size())
            throw InputError({"", 0, option}, item, "expected QUANTITY=COLUMN",
                             "e.g. step=1,fx=2,fy=3,fz=4 or fz=f_cone[3]");
        if (std::find(kQuantities.begin(), kQuantities.end(), q) == kQuantities.end())
            throw InputError({"", 0, option}, q, "unknown quantity",
                             "step, time, fx, fy, fz, tip_z, tip_depth, ke, contacts");
        if (!out.emplace(q, item.substr(eq + 1)).second)
            throw InputError({"", 0, option}, q, "quantity mapped twice", "once each");
        at = comma + 1;
    }
    return out;
}

ConeForceTrace parse_liggghts_force(std::istream& in, const std::string& name,
                                    const ForceColumns& map) {
    TextLines lines(in, name);
    std::string line;
    std::vector<std::pair<int, std::string>> comments;  // before the first data line
    bool data = false;
    while (lines.next(line)) {
        if (is_blank(line)) continue;
        if (!is_comment(line)) {
            data = true;
            break;
        }
        comments.emplace_back(lines.line(), line);
    }
    const std::size_t n_cols = data ? split_whitespace(line).size() : 0;
    Header h;
    for (auto it = comments.rbegin(); it != comments.rend(); ++it) {
        auto words = header_words(it->second);
        if (!data || words.size() == n_cols) {
            h = {std::move(words), it->first};
            break;
        }
    }
    if (!data && h.line == 0)
        throw lines.error_at(1, "", "no header and no data (empty file)",
                             "a header '# step fx fy fz' and one line per sample");
    const int where = h.line > 0 ? h.line : lines.line();  // the header, else the first data
    const std::size_t width = data ? n_cols : h.names.size();
    for (std::size_t i = 0; i < h.names.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (h.names[i] == h.names[j])
                throw lines.error_at(where, h.names[i], "column appears twice in the header");
    // The column of each quantity: the map's, else the header's name for it; -1 if absent.
    std::map<std::string, int> col;
    for (const char* q : kQuantities) {
        int c = -1;
        if (const auto m = map.find(q); m != map.end()) {
            const std::string& v = m->second;
            int k = 0;
            const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), k);
            if (ec == std::errc() && end == v.data() + v.size()) {
                if (k < 1 || static_cast<std::size_t>(k) > width)
                    throw lines.error_at(where, fmt::format("{}={}", q, v),
                                         "mapped column is not in the file",
                                         fmt::format("1 .. {}", width));
                c = k - 1;
            } else {
                const auto f = std::find(h.names.begin(), h.names.end(), v);
                if (f == h.names.end())
                    throw lines.error_at(
                        where, fmt::format("{}={}", q, v),
                        h.line ? "mapped name is not a column of the header"
                               : "mapped by name, but the file has no header naming its columns",
                        h.line ? fmt::format("one of: {}", fmt::join(h.names, " "))
                               : std::string("a 1-based column number"));
                c = static_cast<int>(f - h.names.begin());
            }
        } else {
            for (std::size_t i = 0; i < h.names.size() && c < 0; ++i)
                if (is_alias(q, h.names[i])) c = static_cast<int>(i);
        }
        col[q] = c;
    }
    std::vector<std::string> missing;
    for (const char* q : {"fx", "fy", "fz"})
        if (col[q] < 0) missing.emplace_back(q);
    if (col["step"] < 0 && col["time"] < 0) missing.emplace_back("step or time");
    if (!missing.empty())
        throw lines.error_at(
            where, h.line ? fmt::format("{}", fmt::join(h.names, " ")) : std::string(),
            fmt::format("{} lacks required column(s) {}",
                        h.line ? "the header" : "a file without header", fmt::join(missing, ", ")),
            "fx fy fz and step or time by name (fx or v_fx, TimeStep or step, ...), or "
            "--force-columns step=1,fx=2,fy=3,fz=4 (1-based numbers or header names)");

    ConeForceTrace tr;
    std::vector<double>* force[3] = {&tr.force_x, &tr.force_y, &tr.force_z};
    const int i_step = col["step"], i_time = col["time"], i_z = col["tip_z"];
    const int i_d = col["tip_depth"], i_ke = col["ke"], i_c = col["contacts"];
    const int i_f[3] = {col["fx"], col["fy"], col["fz"]};
    for (bool have = data; have; have = lines.next(line)) {
        if (is_blank(line) || is_comment(line)) continue;
        const auto t = split_whitespace(line);
        if (t.size() != width)
            throw lines.error(line, fmt::format("line has {} values", t.size()),
                              fmt::format("{} (the {} columns)", width,
                                          h.line ? "header's" : "first data line's"));
        if (i_step >= 0) {
            const auto s = parse_integer(t[i_step], lines, "step");
            if (!tr.step.empty() && s <= tr.step.back())
                throw lines.error(
                    std::string(t[i_step]),
                    fmt::format("step does not increase (previous {})", tr.step.back()));
            tr.step.push_back(s);
        }
        if (i_time >= 0) tr.time.push_back(parse_finite(t[i_time], lines, "time"));
        if (i_z >= 0) tr.tip_z.push_back(parse_finite(t[i_z], lines, "tip_z"));
        if (i_d >= 0) tr.tip_depth.push_back(parse_finite(t[i_d], lines, "tip_depth"));
        for (int k = 0; k < 3; ++k) force[k]->push_back(parse_finite(t[i_f[k]], lines, "force"));
        if (i_ke >= 0) tr.kinetic_energy.push_back(parse_finite(t[i_ke], lines, "ke"));
        if (i_c >= 0) {
            const auto n = parse_integer(t[i_c], lines, "contacts");
            if (n < 0) throw lines.error(std::string(t[i_c]), "negative contact count", ">= 0");
            tr.contacts.push_back(n);
        }
    }
    return tr;
}

ConeForceTrace read_liggghts_force(const std::string& path, const ForceColumns& columns) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path, 0, ""}, "", "cannot open the cone force file");
    return parse_liggghts_force(in, path, columns);
}

}  // namespace conepen
