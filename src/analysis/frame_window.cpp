#include "analysis/frame_window.hpp"

#include <cmath>
#include <unordered_map>
#include <vector>

#include "analysis/section.hpp"
#include "core/error.hpp"

namespace conepen::analysis {

std::size_t window_start(std::span<const double> tip_z, std::size_t last, double travel) {
    CONEPEN_CHECK(last < tip_z.size(), "window end outside the frames");
    std::size_t k = last;
    while (k > 0 && std::abs(tip_z[k - 1] - tip_z[last]) <= travel) --k;
    return k;
}

Frame window_mean_frame(std::span<const Frame> frames) {
    if (frames.empty())
        throw InputError({"", 0, "frames"}, "0 frames", "the analysis window is empty",
                         ">= 1 frame");
    for (const Frame& f : frames) validate(f);
    Frame out = frames.back();
    if (frames.size() == 1) return out;
    const std::size_t n = out.size();
    std::vector<double> sum(3 * n, 0.0);
    std::vector<int> count(n, 0);
    std::unordered_map<std::int64_t, std::size_t> slot;
    slot.reserve(n);
    for (std::size_t k = 0; k < n; ++k) slot.emplace(out.id[k], k);
    for (const Frame& f : frames) {
        const bool same_order = f.id == out.id;
        for (std::size_t k = 0; k < f.size(); ++k) {
            std::size_t s = k;
            if (!same_order) {
                const auto it = slot.find(f.id[k]);
                if (it == slot.end()) continue;
                s = it->second;
            }
            for (int c = 0; c < 3; ++c) sum[3 * s + c] += f.velocity[3 * k + c];
            ++count[s];
        }
    }
    for (std::size_t k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) out.velocity[3 * k + c] = sum[3 * k + c] / count[k];
    return out;
}

Frame window_displacement_frame(std::span<const Frame> frames, const PeriodicBox& box) {
    Frame out = window_mean_frame(frames);
    if (frames.size() < 2) return out;
    const Frame& first = frames.front();
    const double elapsed = out.time - first.time;
    if (!(elapsed > 0)) return out;
    std::unordered_map<std::int64_t, std::size_t> at_start;
    at_start.reserve(first.size());
    for (std::size_t k = 0; k < first.size(); ++k) at_start.emplace(first.id[k], k);
    const double length[3] = {box.periodic_x ? box.lx : 0.0, box.periodic_y ? box.ly : 0.0, 0.0};
    for (std::size_t k = 0; k < out.size(); ++k) {
        const auto it = at_start.find(out.id[k]);
        if (it == at_start.end()) continue;
        for (int c = 0; c < 3; ++c) {
            double dx = out.position[3 * k + c] - first.position[3 * it->second + c];
            if (length[c] > 0) dx -= length[c] * std::round(dx / length[c]);
            out.velocity[3 * k + c] = dx / elapsed;
        }
    }
    return out;
}

}  // namespace conepen::analysis
