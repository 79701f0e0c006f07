// The pixels of the PNG files the CLI tests look at (conepen's renders, pdftoppm's pages):
// 8-bit, non-interlaced RGB or RGBA, decoded with zlib (which comes with HDF5, linked through
// conepen_io). Anything else decodes to an empty image.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace conepen::testing {

struct Pixels {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // top row first
};

inline std::uint32_t png_be32(const std::string& s, std::size_t at) {
    return (std::uint32_t(std::uint8_t(s[at])) << 24) |
           (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

inline Pixels read_png(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string s{std::istreambuf_iterator<char>(in), {}};
    Pixels px;
    if (s.size() < 8 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return px;
    std::string idat;
    int channels = 0;
    for (std::size_t at = 8; at + 12 <= s.size();) {
        const std::uint32_t len = png_be32(s, at);
        const std::string type = s.substr(at + 4, 4);
        if (at + 12 + len > s.size()) return {};
        if (type == "IHDR") {
            px.width = static_cast<int>(png_be32(s, at + 8));
            px.height = static_cast<int>(png_be32(s, at + 12));
            const int depth = std::uint8_t(s[at + 16]), colour = std::uint8_t(s[at + 17]);
            if (depth != 8 || (colour != 2 && colour != 6) || s[at + 20] != 0) return {};
            channels = colour == 2 ? 3 : 4;
        } else if (type == "IDAT") {
            idat += s.substr(at + 8, len);
        }
        at += 12 + len;
    }
    if (channels == 0) return {};
    const std::size_t stride = static_cast<std::size_t>(px.width) * channels;
    std::vector<std::uint8_t> raw((stride + 1) * px.height);
    uLongf raw_size = raw.size();
    if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()),
                   idat.size()) != Z_OK ||
        raw_size != raw.size())
        return {};
    std::vector<std::uint8_t> prev(stride, 0), line(stride);
    px.rgb.reserve(static_cast<std::size_t>(px.width) * px.height * 3);
    for (int y = 0; y < px.height; ++y) {
        const std::uint8_t filter = raw[y * (stride + 1)];
        const std::uint8_t* row = &raw[y * (stride + 1) + 1];
        for (std::size_t i = 0; i < stride; ++i) {
            const std::size_t c = static_cast<std::size_t>(channels);
            const int a = i >= c ? line[i - c] : 0, b = prev[i], d = i >= c ? prev[i - c] : 0;
            int predictor = 0;
            if (filter == 1) predictor = a;
            if (filter == 2) predictor = b;
            if (filter == 3) predictor = (a + b) / 2;
            if (filter == 4) {
                const int p = a + b - d, pa = std::abs(p - a), pb = std::abs(p - b),
                          pc = std::abs(p - d);
                predictor = pa <= pb && pa <= pc ? a : (pb <= pc ? b : d);
            }
            line[i] = static_cast<std::uint8_t>(row[i] + predictor);
        }
        for (int x = 0; x < px.width; ++x)
            px.rgb.insert(px.rgb.end(), &line[x * channels], &line[x * channels] + 3);
        prev = line;
    }
    return px;
}

// Rows [row_from, row_to) of an image: how many distinct colours, and the share of the pixels
// that differ from the most common colour (the background) by more than `tolerance` in some
// channel.
struct ColourSpread {
    std::size_t colours = 0;
    double off_background = 0.0;  // [-]
};

inline ColourSpread colour_spread(const Pixels& px, int row_from, int row_to, int tolerance) {
    std::map<std::uint32_t, std::size_t> histogram;
    for (int y = row_from; y < row_to; ++y)
        for (int x = 0; x < px.width; ++x) {
            const std::uint8_t* p = &px.rgb[3 * (static_cast<std::size_t>(y) * px.width + x)];
            ++histogram[(std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]];
        }
    ColourSpread s;
    s.colours = histogram.size();
    if (histogram.empty()) return s;
    std::uint32_t background = 0;
    std::size_t most = 0, total = 0, off = 0;
    for (const auto& [c, n] : histogram) {
        total += n;
        if (n > most) {
            most = n;
            background = c;
        }
    }
    for (const auto& [c, n] : histogram)
        for (int shift : {16, 8, 0})
            if (std::abs(int((c >> shift) & 255) - int((background >> shift) & 255)) > tolerance) {
                off += n;
                break;
            }
    s.off_background = static_cast<double>(off) / static_cast<double>(total);
    return s;
}

}  // namespace conepen::testing
