// Reading validated values out of TOML files (scenes, studies, materials, cones).
//
// A ConfigTable wraps one TOML table and remembers which keys were asked for. Every accessor
// checks type, unit and range and throws InputError naming file, line, dotted key, the value as
// written and the allowed range. reject_unknown() then turns any key that nobody asked for
// into an error that suggests the nearest valid key, so that a typo never passes silently.
//
// A table may contain `from = "relative/path.toml"`: the named file's top-level table is read
// first and the keys written next to `from` override it (materials and cones are shared this
// way). Paths are relative to the file that names them. Nodes keep their own file and line.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/units.hpp"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace conepen {

// An interval of allowed values, in SI. Open or closed at each end.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_closed = true, hi_closed = true;

    static Range any() { return {}; }
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
    static Range non_negative() {
        return {0.0, std::numeric_limits<double>::infinity(), true, true};
    }
    static Range closed(double a, double b) { return {a, b, true, true}; }
    static Range open(double a, double b) { return {a, b, false, false}; }
    static Range left_open(double a, double b) { return {a, b, false, true}; }   // (a, b]
    static Range right_open(double a, double b) { return {a, b, true, false}; }  // [a, b)

    bool contains(double v) const;
    // "(0, 0.5)", "(0, 90) deg", "> 0 m"; angles are shown in degrees.
    std::string describe(const Dimension& d) const;
};

class ConfigTable {
  public:
    // Reads and parses a TOML file; a missing file or a syntax error is an InputError.
    static ConfigTable load_file(const std::string& path);
    // Parses TOML text; `name` stands for the file in messages.
    static ConfigTable load_string(std::string_view text, const std::string& name);

    ConfigTable(ConfigTable&&) noexcept;
    ConfigTable& operator=(ConfigTable&&) noexcept;
    ~ConfigTable();

    bool has(std::string_view key) const;

    // A physical quantity: a number (SI) or a string with units ("2 mm"). Required.
    double quantity(std::string_view key, const Dimension& d, const Range& r) const;
    std::optional<double> optional_quantity(std::string_view key, const Dimension& d,
                                            const Range& r) const;
    double quantity_or(std::string_view key, const Dimension& d, const Range& r,
                       double fallback) const;
    // An array of quantities with a length in [min_len, max_len].
    std::vector<double> quantity_array(std::string_view key, const Dimension& d, const Range& r,
                                       size_t min_len, size_t max_len) const;
    std::optional<std::vector<double>> optional_quantity_array(std::string_view key,
                                                               const Dimension& d, const Range& r,
                                                               size_t min_len,
                                                               size_t max_len) const;

    std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi) const;
    std::int64_t integer_or(std::string_view key, std::int64_t lo, std::int64_t hi,
                            std::int64_t fallback) const;
    bool boolean_or(std::string_view key, bool fallback) const;
    std::string string(std::string_view key) const;
    // An array of strings with a length in [min_len, max_len]. Required.
    std::vector<std::string> string_array(std::string_view key, size_t min_len,
                                          size_t max_len) const;
    std::string string_or(std::string_view key, std::string fallback) const;
    // A string naming a file, resolved as `from` is (core/config.cpp, included_path): an
    // absolute path as it is, a relative one against the folder of the file that writes the
    // key. Empty when the key is absent.
    std::string path_or_empty(std::string_view key) const;
    // A string that must be one of `choices`.
    std::string choice_or(std::string_view key, const std::vector<std::string>& choices,
                          std::string fallback) const;

    ConfigTable table(std::string_view key) const;
    std::optional<ConfigTable> optional_table(std::string_view key) const;

    // Throws for the first key that no accessor asked for, suggesting the nearest known key.
    void reject_unknown() const;

    // An InputError located at `key` of this table (or at the table itself if absent).
    InputError error(std::string_view key, const std::string& problem,
                     const std::string& allowed = {}) const;

    // The table as TOML text, with every `from` resolved (stored in run files).
    std::string dump() const;

    const std::string& file() const { return file_; }
    std::string key_path(std::string_view key) const;  // "bed.box"
    int line() const;                                  // line of this table, 0 if unknown

  private:
    ConfigTable(std::shared_ptr<toml::table> root, const toml::table* table, std::string file,
                std::string prefix);
    const toml::node* node(std::string_view key) const;  // records `key` as known
    InputLocation where(std::string_view key) const;
    InputError missing(std::string_view key, const std::string& allowed) const;
    double to_quantity(const toml::node& n, std::string_view key, const Dimension& d,
                       const Range& r) const;

    std::shared_ptr<toml::table> root_;  // keeps the parsed document alive
    const toml::table* table_;
    std::string file_, prefix_;
    mutable std::set<std::string, std::less<>> known_;
};

// Levenshtein distance, for "did you mean" suggestions.
size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace conepen
