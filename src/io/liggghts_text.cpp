#include "io/liggghts_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace conepen {

bool TextLines::next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
}

InputError TextLines::error(const std::string& value, const std::string& problem,
                            const std::string& allowed) const {
    return error_at(line_, value, problem, allowed);
}

InputError TextLines::error_at(int line, const std::string& value, const std::string& problem,
                               const std::string& allowed) const {
    return InputError({name_, line, ""}, value, problem, allowed);
}

std::vector<std::string_view> split_whitespace(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

bool is_blank(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }

double parse_finite(std::string_view t, const TextLines& lines, std::string_view what) {
    double v = 0.0;
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);  // from_chars takes no '+'
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
        throw lines.error(std::string(t), fmt::format("{} is not a number", what));
    if (!std::isfinite(v))
        throw lines.error(std::string(t), fmt::format("{} is not finite", what), "a finite number");
    return v;
}

std::int64_t parse_integer(std::string_view t, const TextLines& lines, std::string_view what) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
        throw lines.error(std::string(t), fmt::format("{} is not an integer", what));
    return v;
}

int significant_digits(std::string_view t) {
    const std::string_view mantissa = t.substr(0, t.find_first_of("eE"));
    int digits = 0;
    bool leading = true;
    for (const char c : mantissa) {
        if (c < '0' || c > '9') continue;
        if (leading && c == '0') continue;
        leading = false;
        ++digits;
    }
    return digits;
}

double print_resolution(double max_abs, int digits) {
    if (!(max_abs > 0) || digits < 1) return 0.0;
    return 0.5 * std::pow(10.0, std::floor(std::log10(max_abs)) - digits + 1);
}

}  // namespace conepen
