#include "pile_convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "json_values.hpp"

namespace conepen::render {

namespace {

using nlohmann::json;

// The sizes of one material as (N, entry), N ascending; keys that are not positive integers
// are left out.
std::vector<std::pair<double, json>> sizes_of(const json& material) {
    std::vector<std::pair<double, json>> out;
    const json sizes = material.value("sizes", json::object());
    if (!sizes.is_object()) return out;
    for (const auto& [key, entry] : sizes.items()) {
        std::size_t used = 0;
        long long n = 0;
        try {
            n = std::stoll(key, &used);
        } catch (const std::exception&) {
            continue;
        }
        if (used != key.size() || n <= 0 || !entry.is_object()) continue;
        out.emplace_back(static_cast<double>(n), entry);
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
}

// The pours at `where` in each size's entry ("/sleep", "/awake", "/softened/30") as a series
// with 95 % intervals.
IntervalSeries series_of(const std::vector<std::pair<double, json>>& sizes,
                         const json::json_pointer& where, const std::string& label,
                         const std::string& material) {
    IntervalSeries s;
    s.label = label;
    s.material = material;
    for (const auto& [n, entry] : sizes) {
        if (!entry.contains(where)) continue;
        const json& m = entry.at(where);
        if (!m.is_object()) continue;
        const double phi = number_or_nan(m, "phi_mean_deg"), se = number_or_nan(m, "phi_se_deg");
        if (!std::isfinite(phi)) continue;
        s.x.push_back(n);
        s.y.push_back(phi);
        s.lo.push_back(std::isfinite(se) ? phi - 1.96 * se : std::nan(""));
        s.hi.push_back(std::isfinite(se) ? phi + 1.96 * se : std::nan(""));
    }
    return s;
}

// The divisors of E that a material's sizes were also poured with ("30"), in ascending order.
std::vector<std::string> softened_divisors(const std::vector<std::pair<double, json>>& sizes) {
    std::vector<std::string> out;
    for (const auto& [n, entry] : sizes) {
        const json soft = entry.value("softened", json::object());
        if (!soft.is_object()) continue;
        for (const auto& [key, value] : soft.items())
            if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
    }
    std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
        return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
    });
    return out;
}

// A fit of phi(N) drawn from the smallest pile to 4 times the largest, evenly in log N; none
// where the fit has no phi_inf.
void add_fit_curve(IntervalPlot& plot, const json& fit, double smallest, double largest,
                   const std::string& label, const std::string& material) {
    if (!fit.is_object() || !std::isfinite(number_or_nan(fit, "phi_inf_deg"))) return;
    CurveLine c;
    c.material = material;
    c.label = fmt::format("{}: phi(N) = {:.1f} - {:.0f} N^(-1/3) deg", label,
                          number_or_nan(fit, "phi_inf_deg"), number_or_nan(fit, "a_deg"));
    const double lo = smallest, hi = 4.0 * largest;
    constexpr int kPoints = 24;
    for (int k = 0; k < kPoints; ++k) {
        const double n = lo * std::pow(hi / lo, k / double(kPoints - 1));
        c.x.push_back(n);
        c.y.push_back(converged_phi_at(fit, n));
    }
    plot.curves.push_back(std::move(c));
}

}  // namespace

double converged_phi_at(const json& convergence, double n) {
    return number_or_nan(convergence, "phi_inf_deg") -
           number_or_nan(convergence, "a_deg") * std::pow(n, -1.0 / 3.0);
}

IntervalPlot pile_convergence_plot(const json& piles) {
    IntervalPlot plot;
    plot.title = "The angle of repose against the pile's size";
    plot.x_title = "N, grains poured (-)";
    plot.y_title = "phi (deg)";
    plot.y_unit = "deg";
    plot.log_x = true;
    const json materials = piles.value("materials", json::object());
    if (!materials.is_object()) return plot;
    for (const auto& [name, m] : materials.items()) {
        if (!m.is_object()) continue;
        const auto sizes = sizes_of(m);
        const std::string type = type_label(name);
        for (auto [mode, words] :
             {std::pair{"/sleep", "sleeping grains"}, std::pair{"/awake", "every grain awake"}}) {
            IntervalSeries s =
                series_of(sizes, json::json_pointer(mode), type + ", " + words, name);
            if (!s.x.empty()) plot.series.push_back(std::move(s));
        }
        const std::vector<std::string> divisors = softened_divisors(sizes);
        for (const std::string& f : divisors) {
            IntervalSeries s = series_of(sizes, json::json_pointer("/softened/" + f),
                                         fmt::format("{}, E / {}", type, f), name);
            if (!s.x.empty()) plot.series.push_back(std::move(s));
        }
        if (!sizes.empty()) {
            const double smallest = sizes.front().first, largest = sizes.back().first;
            add_fit_curve(plot, m.value("convergence", json()), smallest, largest, type, name);
            const json soft_fits = m.value("convergence_softened", json::object());
            for (const std::string& f : divisors)
                if (soft_fits.is_object() && soft_fits.contains(f))
                    add_fit_curve(plot, soft_fits.at(f), smallest, largest,
                                  fmt::format("{}, E / {}", type, f), name);
        }
        const double paper = number_or_nan(m, "paper_phi_deg");
        if (std::isfinite(paper))
            plot.references.push_back(
                {fmt::format("{}: the paper's phi = {:.1f} deg", type, paper), paper, name});
    }
    return plot;
}

}  // namespace conepen::render
