#include "core/config.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/data_path.hpp"

namespace conepen {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------- Range
bool Range::contains(double v) const {
    if (std::isnan(v)) return false;
    const bool lo_ok = lo_closed ? v >= lo : v > lo;
    const bool hi_ok = hi_closed ? v <= hi : v < hi;
    return lo_ok && hi_ok;
}

std::string Range::describe(const Dimension& d) const {
    const bool is_angle = d == dim::angle;
    const double s = is_angle ? 180.0 / kPi : 1.0;
    const std::string unit = is_angle ? " deg" : (d == dim::none ? "" : " " + si_unit_name(d));
    const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
    if (lo_inf && hi_inf) return "any value";
    if (hi_inf) return fmt::format("{} {:g}{}", lo_closed ? ">=" : ">", lo * s, unit);
    if (lo_inf) return fmt::format("{} {:g}{}", hi_closed ? "<=" : "<", hi * s, unit);
    return fmt::format("{}{:g}, {:g}{}{}", lo_closed ? "[" : "(", lo * s, hi * s,
                       hi_closed ? "]" : ")", unit);
}

size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min(
                {prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// -------------------------------------------------------------------------- file loading
namespace {

std::string node_file(const toml::node& n, const std::string& fallback) {
    const auto& p = n.source().path;
    return p ? *p : fallback;
}

toml::table parse_or_throw(std::string_view text, const std::string& name) {
    try {
        return toml::parse(text, std::string_view(name));
    } catch (const toml::parse_error& e) {
        throw InputError({name, static_cast<int>(e.source().begin.line), ""}, "",
                         fmt::format("TOML syntax error: {}", e.description()));
    }
}

toml::table read_file_table(const std::string& path, const InputLocation& from) {
    // Only regular files: a directory reads as an empty table, a device ("/dev/zero") or a
    // FIFO never ends.
    std::error_code ec;
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
        throw InputError(from, path, "not a regular file", "a TOML file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(from, path, "file not found or not readable");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_or_throw(ss.str(), path);
}

void deep_merge(toml::table& base, const toml::table& over) {
    for (auto&& [k, v] : over) {
        if (k.str() == "from") continue;
        auto* bt = base.get_as<toml::table>(k.str());
        if (bt && v.is_table()) {
            deep_merge(*bt, *v.as_table());
        } else {
            base.insert_or_assign(k.str(), v);
        }
    }
}

// The file a `from` names: an absolute path as it is; a relative one against the folder of the
// including file, else against conepen's data folder (so `from = "materials/B.toml"` works
// from anywhere); the first when neither exists, for the error to name.
std::string included_path(const std::string& rel, const std::string& including_file) {
    if (fs::path(rel).is_absolute()) return fs::path(rel).lexically_normal().string();
    const fs::path beside = (fs::path(including_file).parent_path() / rel).lexically_normal();
    std::error_code ec;
    if (fs::exists(beside, ec)) return beside.string();
    try {
        const fs::path shipped = fs::path(data_path(rel)).lexically_normal();
        if (fs::exists(shipped, ec)) return shipped.string();
    } catch (const RuntimeFailure&) {  // no data folder beside this executable
    }
    return beside.string();
}

// If `t` has a `from` key, returns the included file's table with `t`'s keys merged on top.
std::shared_ptr<toml::table> resolve_from(const toml::table& t, const std::string& file,
                                          const std::string& key_prefix, int depth) {
    const toml::node* f = t.get("from");
    if (!f) return nullptr;
    const InputLocation loc{node_file(*f, file), static_cast<int>(f->source().begin.line),
                            key_prefix + "from"};
    if (!f->is_string()) throw InputError(loc, "", "must be a string naming a TOML file");
    if (depth > 8) throw InputError(loc, "", "`from` nested more than 8 deep (a cycle?)");
    const std::string rel = f->value<std::string>().value();
    const std::string path = included_path(rel, loc.file);
    auto included = std::make_shared<toml::table>(read_file_table(path, loc));
    if (auto nested = resolve_from(*included, path, key_prefix, depth + 1)) included = nested;
    deep_merge(*included, t);
    return included;
}

std::string node_text(const toml::node& n) {
    if (auto s = n.value<std::string>(); s && n.is_string()) return "\"" + *s + "\"";
    // The shortest text that reads back as the same double: 0.3, not 0.29999999999999999.
    if (n.is_floating_point()) return fmt::format("{}", n.value<double>().value());
    std::ostringstream ss;
    n.visit([&](auto&& v) {
        if constexpr (toml::is_table<decltype(v)>)
            ss << "{table}";
        else if constexpr (toml::is_array<decltype(v)>)
            ss << toml::toml_formatter(v, toml::format_flags::none);
        else
            ss << v;
    });
    return ss.str();
}

}  // namespace

ConfigTable::ConfigTable(std::shared_ptr<toml::table> root, const toml::table* table,
                         std::string file, std::string prefix)
    : root_(std::move(root)), table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}
ConfigTable::ConfigTable(ConfigTable&&) noexcept = default;
ConfigTable& ConfigTable::operator=(ConfigTable&&) noexcept = default;
ConfigTable::~ConfigTable() = default;

ConfigTable ConfigTable::load_file(const std::string& path) {
    auto root = std::make_shared<toml::table>(read_file_table(path, {path, 0, ""}));
    if (auto merged = resolve_from(*root, path, "", 0)) root = merged;
    const toml::table* t = root.get();
    return ConfigTable(std::move(root), t, path, "");
}

ConfigTable ConfigTable::load_string(std::string_view text, const std::string& name) {
    auto root = std::make_shared<toml::table>(parse_or_throw(text, name));
    if (auto merged = resolve_from(*root, name, "", 0)) root = merged;
    const toml::table* t = root.get();
    return ConfigTable(std::move(root), t, name, "");
}

// ------------------------------------------------------------------------------ accessors
std::string ConfigTable::key_path(std::string_view key) const { return prefix_ + std::string(key); }

int ConfigTable::line() const { return static_cast<int>(table_->source().begin.line); }

const toml::node* ConfigTable::node(std::string_view key) const {
    known_.emplace(key);
    return table_->get(key);
}

bool ConfigTable::has(std::string_view key) const { return node(key) != nullptr; }

InputLocation ConfigTable::where(std::string_view key) const {
    if (const toml::node* n = table_->get(key))
        return {node_file(*n, file_), static_cast<int>(n->source().begin.line), key_path(key)};
    return {node_file(*table_, file_), line(), key_path(key)};
}

InputError ConfigTable::error(std::string_view key, const std::string& problem,
                              const std::string& allowed) const {
    const toml::node* n = table_->get(key);
    return InputError(where(key), n ? node_text(*n) : "", problem, allowed);
}

double ConfigTable::to_quantity(const toml::node& n, std::string_view key, const Dimension& d,
                                const Range& r) const {
    double v = 0.0;
    if (n.is_integer()) {
        // value<double>() refuses integers beyond 2^53; the nearest double is meant.
        v = static_cast<double>(n.value<std::int64_t>().value());
    } else if (n.is_number()) {
        v = n.value<double>().value();
    } else if (n.is_string()) {
        Quantity q;
        try {
            q = parse_quantity(n.value<std::string>().value());
        } catch (const std::invalid_argument& e) {
            throw InputError(where(key), node_text(n), e.what(),
                             "a number in " + si_unit_name(d) + " or a string with units");
        }
        if (!(q.dimension == d))
            throw InputError(where(key), node_text(n),
                             fmt::format("unit has dimension {} but this key expects {}",
                                         si_unit_name(q.dimension), si_unit_name(d)),
                             "units of " + si_unit_name(d));
        v = q.value;
    } else {
        throw InputError(where(key), node_text(n), "wrong type: expected a number or a string",
                         "a number in " + si_unit_name(d) + " or a string with units");
    }
    if (!std::isfinite(v)) throw InputError(where(key), node_text(n), "value is not finite");
    if (!r.contains(v)) {
        std::string hint;
        if (d == dim::angle && n.is_number() && v > 2 * kPi)
            hint = fmt::format("; a bare number is read as radians, did you mean \"{:g} deg\"?", v);
        throw InputError(where(key), node_text(n), "value out of range" + hint, r.describe(d));
    }
    return v;
}

InputError ConfigTable::missing(std::string_view key, const std::string& allowed) const {
    // A near miss among the keys present is most likely a typo of this one: point at it.
    for (auto&& [k, v] : *table_) {
        const std::string present(k.str());
        if (known_.count(present) || edit_distance(present, key) > 2) continue;
        return InputError(
            {node_file(v, file_), static_cast<int>(v.source().begin.line), key_path(key)}, "",
            fmt::format("missing required key; found unknown key '{}' here, "
                        "did you mean '{}'?",
                        key_path(present), key_path(key)),
            allowed);
    }
    return error(key, "missing required key", allowed);
}

double ConfigTable::quantity(std::string_view key, const Dimension& d, const Range& r) const {
    const toml::node* n = node(key);
    if (!n) throw missing(key, "units of " + si_unit_name(d));
    return to_quantity(*n, key, d, r);
}

std::optional<double> ConfigTable::optional_quantity(std::string_view key, const Dimension& d,
                                                     const Range& r) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return to_quantity(*n, key, d, r);
}

double ConfigTable::quantity_or(std::string_view key, const Dimension& d, const Range& r,
                                double fallback) const {
    return optional_quantity(key, d, r).value_or(fallback);
}

std::optional<std::vector<double>> ConfigTable::optional_quantity_array(std::string_view key,
                                                                        const Dimension& d,
                                                                        const Range& r,
                                                                        size_t min_len,
                                                                        size_t max_len) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* arr = n->as_array();
    const std::string len_text =
        min_len == max_len ? fmt::format("{}", min_len) : fmt::format("{} to {}", min_len, max_len);
    if (!arr) throw error(key, "wrong type: expected an array", "an array of " + len_text);
    if (arr->size() < min_len || arr->size() > max_len)
        throw error(key, fmt::format("array has {} elements", arr->size()),
                    "an array of " + len_text);
    std::vector<double> out;
    for (const auto& e : *arr) out.push_back(to_quantity(e, key, d, r));
    return out;
}

std::vector<double> ConfigTable::quantity_array(std::string_view key, const Dimension& d,
                                                const Range& r, size_t min_len,
                                                size_t max_len) const {
    auto v = optional_quantity_array(key, d, r, min_len, max_len);
    if (!v) throw missing(key, "an array");
    return *v;
}

std::int64_t ConfigTable::integer_or(std::string_view key, std::int64_t lo, std::int64_t hi,
                                     std::int64_t fallback) const {
    const toml::node* n = node(key);
    if (!n) return fallback;
    const std::string allowed = fmt::format("an integer in [{}, {}]", lo, hi);
    if (!n->is_integer()) throw error(key, "wrong type: expected an integer", allowed);
    const auto v = n->value<std::int64_t>().value();
    if (v < lo || v > hi) throw error(key, "value out of range", allowed);
    return v;
}

std::int64_t ConfigTable::integer(std::string_view key, std::int64_t lo, std::int64_t hi) const {
    if (!has(key)) throw missing(key, fmt::format("[{}, {}]", lo, hi));
    return integer_or(key, lo, hi, 0);
}

bool ConfigTable::boolean_or(std::string_view key, bool fallback) const {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_boolean()) throw error(key, "wrong type: expected a boolean", "true or false");
    return n->value<bool>().value();
}

std::string ConfigTable::string_or(std::string_view key, std::string fallback) const {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_string()) throw error(key, "wrong type: expected a string");
    return n->value<std::string>().value();
}

std::string ConfigTable::string(std::string_view key) const {
    if (!has(key)) throw missing(key, "a string");
    return string_or(key, "");
}

std::vector<std::string> ConfigTable::string_array(std::string_view key, size_t min_len,
                                                   size_t max_len) const {
    const toml::node* n = node(key);
    if (!n) throw missing(key, "an array of strings");
    const auto* arr = n->as_array();
    const std::string allowed = fmt::format("an array of {} to {} strings", min_len, max_len);
    if (!arr) throw error(key, "wrong type: expected an array", allowed);
    if (arr->size() < min_len || arr->size() > max_len)
        throw error(key, fmt::format("array has {} elements", arr->size()), allowed);
    std::vector<std::string> out;
    for (const auto& e : *arr) {
        if (!e.is_string()) throw error(key, "wrong type: expected strings", allowed);
        out.push_back(e.value<std::string>().value());
    }
    return out;
}

std::string ConfigTable::path_or_empty(std::string_view key) const {
    const std::string rel = string_or(key, "");
    if (rel.empty()) {
        if (has(key)) throw error(key, "empty path", "a file name");
        return rel;
    }
    if (fs::path(rel).is_absolute()) return fs::path(rel).lexically_normal().string();
    const toml::node* n = table_->get(key);
    return (fs::path(node_file(*n, file_)).parent_path() / rel).lexically_normal().string();
}

std::string ConfigTable::choice_or(std::string_view key, const std::vector<std::string>& choices,
                                   std::string fallback) const {
    std::string v = string_or(key, fallback);
    for (const auto& c : choices)
        if (c == v) return v;
    throw error(key, "unknown choice", fmt::format("one of: {}", fmt::join(choices, ", ")));
}

std::optional<ConfigTable> ConfigTable::optional_table(std::string_view key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const auto* t = n->as_table();
    if (!t) throw error(key, "wrong type: expected a table", "a [" + key_path(key) + "] table");
    const std::string prefix = key_path(key) + ".";
    if (auto merged = resolve_from(*t, node_file(*t, file_), prefix, 0)) {
        const toml::table* m = merged.get();
        return ConfigTable(std::move(merged), m, file_, prefix);
    }
    return ConfigTable(root_, t, file_, prefix);
}

ConfigTable ConfigTable::table(std::string_view key) const {
    auto t = optional_table(key);
    if (!t) throw missing(key, "a [" + key_path(key) + "] table");
    return std::move(*t);
}

namespace {
// A copy of `t` in which every sub-table's `from` is resolved the way optional_table() does it
// (paths relative to the file the sub-table comes from, else `file`), at every depth.
toml::table resolved_copy(const toml::table& t, const std::string& file,
                          const std::string& prefix) {
    toml::table out;
    for (auto&& [k, v] : t) {
        const auto* sub = v.as_table();
        if (!sub) {
            out.insert_or_assign(k.str(), v);
            continue;
        }
        const std::string sub_prefix = prefix + std::string(k.str()) + ".";
        const auto merged = resolve_from(*sub, node_file(*sub, file), sub_prefix, 0);
        out.insert_or_assign(k.str(), resolved_copy(merged ? *merged : *sub, file, sub_prefix));
    }
    return out;
}
}  // namespace

std::string ConfigTable::dump() const {
    std::ostringstream ss;
    ss << toml::toml_formatter(resolved_copy(*table_, file_, prefix_), toml::format_flags::none);
    return ss.str();
}

void ConfigTable::reject_unknown() const {
    for (auto&& [k, v] : *table_) {
        const std::string key(k.str());
        if (key == "from" || known_.count(key)) continue;
        std::string best;
        size_t best_d = std::numeric_limits<size_t>::max();
        for (const auto& cand : known_) {
            const size_t dd = edit_distance(key, cand);
            if (dd < best_d) best_d = dd, best = cand;
        }
        std::string allowed;
        if (!best.empty() && best_d <= std::max<size_t>(2, key.size() / 3))
            allowed = fmt::format("did you mean '{}'?", key_path(best));
        else if (!known_.empty())
            allowed = fmt::format("valid keys here: {}", fmt::join(known_, ", "));
        throw InputError(
            {node_file(v, file_), static_cast<int>(v.source().begin.line), key_path(key)}, "",
            "unknown key", allowed);
    }
}

}  // namespace conepen
