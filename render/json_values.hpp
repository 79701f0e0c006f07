// The values of the study index's JSON that the charts read, taken as a hand-edited or older
// index may give them: a number (NaN where the key is absent or not a number), a string (the
// fallback where it is not one), an array of numbers (NaN for each entry that is not one); and
// a material's name as the charts label it ("Type B" for "B").
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace conepen::render {

inline double number_or_nan(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>()
                                            : std::numeric_limits<double>::quiet_NaN();
}

inline std::string text_or(const nlohmann::json& j, const char* key, const std::string& fallback) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

inline std::vector<double> numbers_of(const nlohmann::json& j, const char* key) {
    std::vector<double> out;
    for (const nlohmann::json& v : j.value(key, nlohmann::json::array()))
        out.push_back(v.is_number() ? v.get<double>() : std::nan(""));
    return out;
}

inline std::string type_label(const std::string& material) {
    return material.size() == 1 ? "Type " + material : material;
}

}  // namespace conepen::render
