// Line-by-line reading of the whitespace-separated text files LIGGGHTS writes (dumps, the cone
// force file): tokenising, strict number parsing, and InputErrors that name file and line.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace conepen {

class TextLines {
  public:
    TextLines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
    // Next line without its line end (CR stripped); false at end of file.
    bool next(std::string& line);
    int line() const { return line_; }  // 1-based number of the last line read
    const std::string& name() const { return name_; }
    InputError error(const std::string& value, const std::string& problem,
                     const std::string& allowed = {}) const;
    InputError error_at(int line, const std::string& value, const std::string& problem,
                        const std::string& allowed = {}) const;

  private:
    std::istream& in_;
    std::string name_;
    int line_ = 0;
};

std::vector<std::string_view> split_whitespace(std::string_view line);
bool is_blank(std::string_view line);
// Parse a whole token as a finite double / an integer; throw lines.error(...) otherwise.
double parse_finite(std::string_view token, const TextLines& lines, std::string_view what);
std::int64_t parse_integer(std::string_view token, const TextLines& lines, std::string_view what);
// Significant digits a number was written with: "0.0123457" 6, "1.5e-03" 2, "0.010" 2, "0" 0.
// %g drops trailing zeros, so one token understates its format's precision; the most digits
// of a file's tokens give it ("%g": 6).
int significant_digits(std::string_view token);
// Half a unit in the last of `digits` significant digits of a value of magnitude `max_abs`:
// the largest rounding error of values up to max_abs printed with that many digits.
double print_resolution(double max_abs, int digits);

}  // namespace conepen
