#include "study/given_bed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "core/error.hpp"
#include "dem/integrator.hpp"

namespace conepen::study {

namespace {

// Where grain k of the file is reported: the file, its line (dumps), its id.
InputLocation grain_at(const BedFile& b, std::size_t k) {
    return {b.source.file, b.line.empty() ? 0 : b.line[k],
            fmt::format("grain id {}", b.grains.id[k])};
}

void check_box(const BedFile& b, const Scene& sc) {
    const double side[2] = {sc.bed.width, sc.bed.depth};
    const double extent[2] = {b.lx, b.ly};
    const double res[2] = {b.box_resolution_x, b.box_resolution_y};
    const std::string* boundary[2] = {&b.boundary_x, &b.boundary_y};
    const char* axis[2] = {"x", "y"};
    const char* key[2] = {"bed.width", "bed.depth"};
    for (int a = 0; a < 2; ++a) {
        if (!boundary[a]->empty() && *boundary[a] != "pp")
            throw InputError({b.source.file, 0, fmt::format("BOX BOUNDS {}", axis[a])},
                             *boundary[a], "the dump's box is not periodic along this side",
                             "pp (conepen's box is periodic in x and y)");
        const double tol = std::max(1e-6 * side[a], 2 * res[a]);
        if (!(std::abs(extent[a] - side[a]) <= tol))
            throw InputError({b.source.file, 0, fmt::format("box {} extent", axis[a])},
                             fmt::format("{:.9g} m", extent[a]),
                             fmt::format("the file's box does not match the scene's {} = {:.9g} m",
                                         key[a], side[a]),
                             fmt::format("{:.9g} m within {:.3g} m", side[a], tol));
    }
}

// Wraps the file's x or y (shifted to the box's origin) into [0, side); throws unless it lies
// in [-tol, side + tol].
double wrap_into(double u, double side, double tol, const BedFile& b, std::size_t k,
                 const char* name) {
    if (!(u >= -tol && u <= side + tol))
        throw InputError(grain_at(b, k), fmt::format("{} = {:.9g} m", name, u),
                         "the grain lies outside the periodic cell",
                         fmt::format("[0, {:.9g}) m (within {:.3g} m)", side, tol));
    if (u < 0) u += side;
    if (u >= side) u -= side;
    return std::clamp(u, 0.0, std::nextafter(side, 0.0));
}

struct Placed {
    std::vector<dem::Vec3> x;  // in the box: x, y wrapped into [0, side) [m]
};

Placed checked_positions(const BedFile& b, const Scene& sc) {
    const Frame& f = b.grains;
    const double tol = b.position_resolution;
    const double w = sc.bed.width, d = sc.bed.depth, guard = sc.numerics.max_overlap;
    Placed p;
    p.x.resize(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double r = f.radius[k], z = f.position[3 * k + 2];
        p.x[k] = {wrap_into(f.position[3 * k] - b.x_lo, w, tol, b, k, "x - x_lo"),
                  wrap_into(f.position[3 * k + 1] - b.y_lo, d, tol, b, k, "y - y_lo"), z};
        if (z < r * (1 - guard) - tol)
            throw InputError(
                grain_at(b, k), fmt::format("z = {:.9g} m, r = {:.9g} m", z, r),
                "the grain lies below the floor (z = 0) beyond the overlap guard",
                fmt::format("z >= r (1 - numerics.max_overlap) = {:.9g} m", r * (1 - guard)));
        if (z + r > b.z_top + tol)
            throw InputError(grain_at(b, k), fmt::format("z + r = {:.9g} m", z + r),
                             "the grain reaches above the top of the file's box",
                             fmt::format("<= {:.9g} m", b.z_top));
    }
    return p;
}

// Every pair closer than the sum of its radii, by a hash of cells of the largest diameter.
void check_overlaps(const BedFile& b, const Placed& p, const Scene& sc) {
    const Frame& f = b.grains;
    if (f.size() < 2) return;
    const double r_max = *std::max_element(f.radius.begin(), f.radius.end());
    const double w = sc.bed.width, d = sc.bed.depth;
    const auto nx = std::max<std::int64_t>(1, static_cast<std::int64_t>(w / (2 * r_max)));
    const auto ny = std::max<std::int64_t>(1, static_cast<std::int64_t>(d / (2 * r_max)));
    const double cz = 2 * r_max;
    const auto cell_of = [&](const dem::Vec3& x) {
        const auto ix = std::min(nx - 1, static_cast<std::int64_t>(x.x / w * nx));
        const auto iy = std::min(ny - 1, static_cast<std::int64_t>(x.y / d * ny));
        const auto iz = static_cast<std::int64_t>(std::floor(x.z / cz));
        return std::array<std::int64_t, 3>{ix, iy, iz};
    };
    const auto key = [&](std::int64_t ix, std::int64_t iy, std::int64_t iz) {
        return (iz * ny + iy) * nx + ix;
    };
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const auto c = cell_of(p.x[k]);
        cells[key(c[0], c[1], c[2])].push_back(k);
    }
    const dem::Box box{w, d, true, true};
    const double slack = 2 * (std::sqrt(3.0) * b.position_resolution + b.radius_resolution);
    // The distinct neighbour cells along a side of n cells (all of them when n < 3).
    const auto around = [](std::int64_t c, std::int64_t n) {
        if (n < 3) {
            std::vector<std::int64_t> all(static_cast<std::size_t>(n));
            std::iota(all.begin(), all.end(), 0);
            return all;
        }
        return std::vector<std::int64_t>{(c + n - 1) % n, c, (c + 1) % n};
    };
    for (std::size_t i = 0; i < f.size(); ++i) {
        const auto c = cell_of(p.x[i]);
        for (std::int64_t iz = c[2] - 1; iz <= c[2] + 1; ++iz)
            for (const std::int64_t iy : around(c[1], ny))
                for (const std::int64_t ix : around(c[0], nx)) {
                    const auto it = cells.find(key(ix, iy, iz));
                    if (it == cells.end()) continue;
                    for (const std::size_t j : it->second) {
                        if (j <= i) continue;
                        const double dist = norm(box.delta(p.x[i], p.x[j]));
                        const double r_min = std::min(f.radius[i], f.radius[j]);
                        const double delta = f.radius[i] + f.radius[j] - dist;
                        const double ratio = delta / r_min;
                        if ((delta - slack) / r_min > sc.numerics.max_overlap)
                            throw InputError(
                                grain_at(b, i),
                                fmt::format("delta / min(r_i, r_j) = {:.4g} with grain id {}",
                                            ratio, f.id[j]),
                                "two grains overlap beyond the scene's overlap guard",
                                fmt::format("<= numerics.max_overlap = {:g}",
                                            sc.numerics.max_overlap));
                    }
                }
    }
}

}  // namespace

void check_bed_file(const BedFile& b, const Scene& sc) {
    check_box(b, sc);
    check_overlaps(b, checked_positions(b, sc), sc);
}

std::vector<double> positions_in_box(const BedFile& b, const Scene& sc) {
    check_box(b, sc);
    const Frame& f = b.grains;
    const double side[2] = {sc.bed.width, sc.bed.depth}, lo[2] = {b.x_lo, b.y_lo};
    std::vector<double> out = f.position;
    for (std::size_t k = 0; k < f.size(); ++k)
        for (int a = 0; a < 2; ++a) {
            double u = std::fmod(out[3 * k + a] - lo[a], side[a]);
            if (u < 0) u += side[a];
            out[3 * k + a] = std::min(u, std::nextafter(side[a], 0.0));
        }
    return out;
}

dem::BedReport place_bed_file(dem::System& s, const BedFile& b, const Scene& sc) {
    check_box(b, sc);
    const Placed p = checked_positions(b, sc);
    check_overlaps(b, p, sc);
    const Frame& f = b.grains;
    if (f.size() == 0)
        throw InputError({b.source.file, 0, ""}, "0 grains", "the file holds no grains",
                         "a bed of at least one grain");
    double top = sc.bed.height;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const dem::Vec3 v = f.velocity.empty() ? dem::Vec3{}
                                               : dem::Vec3{f.velocity[3 * k], f.velocity[3 * k + 1],
                                                           f.velocity[3 * k + 2]};
        const std::size_t i = s.particles.add(f.radius[k], s.materials.density, p.x[k], v);
        if (!f.angular_velocity.empty())
            s.particles.omega[i] = {f.angular_velocity[3 * k], f.angular_velocity[3 * k + 1],
                                    f.angular_velocity[3 * k + 2]};
        top = std::max(top, p.x[k].z + f.radius[k]);
    }
    s.box.z_max = 2 * top;
    dem::prepare_neighbors(s, sc.numerics.skin * sc.mean_diameter());
    dem::initialize(s);
    dem::BedReport rep = dem::measure_bed(s, sc);
    rep.source = b.source;
    return rep;
}

}  // namespace conepen::study
