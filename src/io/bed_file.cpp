#include "io/bed_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "io/grains_source_record.hpp"
#include "io/liggghts_dump.hpp"
#include "io/run_file.hpp"

namespace conepen {

namespace {

// The frame's grains in ascending id order (and `line` with them).
void sort_by_id(Frame& f, std::vector<int>& line) {
    std::vector<std::size_t> order(f.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return f.id[a] < f.id[b]; });
    Frame g = f;
    std::vector<int> l = line;
    const auto take3 = [&](const std::vector<double>& from, std::vector<double>& to) {
        if (from.empty()) return;
        for (std::size_t k = 0; k < order.size(); ++k)
            for (int a = 0; a < 3; ++a) to[3 * k + a] = from[3 * order[k] + a];
    };
    for (std::size_t k = 0; k < order.size(); ++k) {
        g.id[k] = f.id[order[k]];
        g.radius[k] = f.radius[order[k]];
        if (!line.empty()) l[k] = line[order[k]];
    }
    take3(f.position, g.position);
    take3(f.velocity, g.velocity);
    take3(f.angular_velocity, g.angular_velocity);
    f = std::move(g);
    line = std::move(l);
}

}  // namespace

BedFile bed_file_of(DumpSnapshot d, const std::string& path) {
    if (d.box.triclinic)
        throw InputError({path, 0, ""}, "xy xz yz", "the dump's box is triclinic",
                         "an orthogonal box, periodic in x and y");
    BedFile b;
    b.grains = std::move(d.frame);
    b.line = std::move(d.line);
    b.source.format = "liggghts-dump";
    b.source.step = b.grains.step;
    b.source.velocity = d.has_velocity;
    b.source.angular_velocity = d.has_angular_velocity;
    b.x_lo = d.box.lo[0];
    b.y_lo = d.box.lo[1];
    b.lx = d.box.hi[0] - d.box.lo[0];
    b.ly = d.box.hi[1] - d.box.lo[1];
    const std::string& bz = d.box.boundary[2];
    // A fixed (or unwritten) upper z bound is the top of the box; a shrink-wrapped one follows
    // the grains and bounds nothing.
    if (bz.size() != 2 || bz[1] == 'f' || bz[1] == 'p') b.z_top = d.box.hi[2];
    b.boundary_x = d.box.boundary[0];
    b.boundary_y = d.box.boundary[1];
    b.box_resolution_x = d.box_resolution[0];
    b.box_resolution_y = d.box_resolution[1];
    b.position_resolution = d.position_resolution;
    b.radius_resolution = d.radius_resolution;
    sort_by_id(b.grains, b.line);
    b.source.file = path;
    describe_file(path, b.source);
    return b;
}

namespace {

BedFile read_dump_bed(const std::string& path) {
    auto snaps = read_liggghts_dump(path, {.require_motion = false});
    if (snaps.size() != 1)
        throw InputError({path, 0, ""}, fmt::format("{} timesteps", snaps.size()),
                         "the dump holds more than one timestep: which is the bed is not clear",
                         "a dump of one timestep (dump_modify ... first, or one file per step)");
    return bed_file_of(std::move(snaps.front()), path);
}

BedFile read_run_bed(const std::string& path) {
    const RunReader run(path);
    BedFile b;
    b.source.format = "conepen-run";
    b.lx = run.scalar("scene", "bed/width");
    b.ly = run.scalar("scene", "bed/depth");
    for (const std::string& name : run.frame_names()) {
        Frame f = run.read_frame(name);
        // The cone not in the bed yet: inactive (NaN), or its tip at or above the surface.
        if (!(f.tip_depth > 0)) {
            if (f.position.empty())
                throw InputError({path, 0, "frames/" + name + "/position"}, "",
                                 "the run file's bed frame stores no positions",
                                 "a run whose outputs.fields include \"position\"");
            b.grains = std::move(f);
            b.source.step = b.grains.step;
            b.source.velocity = !b.grains.velocity.empty();
            b.source.angular_velocity = !b.grains.angular_velocity.empty();
            sort_by_id(b.grains, b.line);
            return b;
        }
    }
    throw InputError({path, 0, "frames"}, fmt::format("{} frames", run.frame_names().size()),
                     "the run file holds no frame of the bed before the cone entered it",
                     "a run of kind = \"bed\" (its end state is the settled bed), or a frame "
                     "with the tip at or above the surface");
}

}  // namespace

BedFile read_bed_file(const std::string& path) {
    if (!is_conepen_run_file(path)) return read_dump_bed(path);
    BedFile b = read_run_bed(path);
    b.source.file = path;
    describe_file(path, b.source);
    return b;
}

}  // namespace conepen
