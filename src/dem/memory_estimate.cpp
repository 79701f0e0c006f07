#include "dem/memory_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "dem/bed.hpp"

namespace conepen::dem {

namespace {
template <class T>
std::size_t bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}
}  // namespace

MemoryEstimate estimate_memory(const Scene& sc) {
    MemoryEstimate e;
    const auto d = sc.scaled_diameters();
    const double d_mean = sc.mean_diameter();  // [m]
    if (sc.kind == "sandpile") {
        const double per_side = d_mean > 0 ? sc.sandpile.box_width / d_mean : 0.0;
        e.grains = sc.sandpile.grains + static_cast<std::int64_t>(std::ceil(per_side * per_side));
        e.frames = 1;
    } else {
        e.grains =
            grain_count_for(sc.bed.width * sc.bed.depth, sc.bed.height, sc.bed.packing_fraction,
                            mean_grain_volume(sc.material, sc.bed.grain_scale));
        const OutputSpec& o = sc.outputs;
        e.frames = static_cast<std::int64_t>(o.frame_depths.size() + o.frame_times.size()) +
                   o.frames_per_run + o.window_frames + 1;  // + the end state
    }
    e.grains = std::max<std::int64_t>(e.grains, 0);
    double stored = 2 * sizeof(double);  // id and radius
    for (const char* f : {"position", "velocity", "angular_velocity"})
        if (sc.outputs.stores(f)) stored += 3 * sizeof(double);
    const double checkpoint = 2.0 * kEngineBytesPerGrain;
    const double run_file = 2.0 * static_cast<double>(e.frames) * stored;
    e.bytes =
        static_cast<double>(e.grains) * (kEngineBytesPerGrain + std::max(checkpoint, run_file));
    return e;
}

std::size_t engine_heap_bytes(const System& s) {
    const Particles& p = s.particles;
    std::size_t b = bytes(p.id) + bytes(p.radius) + bytes(p.inv_mass) + bytes(p.inv_inertia) +
                    bytes(p.position) + bytes(p.velocity) + bytes(p.omega) + bytes(p.force) +
                    bytes(p.torque) + bytes(p.floor_history) + bytes(p.cone_history) +
                    bytes(p.wall_touching) + bytes(p.sleep_state) + bytes(p.quiet_checks) +
                    bytes(p.sleep_anchor) + bytes(p.kept_force) + bytes(p.kept_torque);
    const NeighborList& nl = s.neighbors;
    b += bytes(nl.offset) + bytes(nl.partner) + bytes(nl.partner_id) + bytes(nl.owner_id) +
         bytes(nl.history_by_slot) + bytes(nl.slot) + bytes(nl.reference_position) +
         bytes(nl.maybe_active) + bytes(nl.partner_offset) + bytes(nl.partner_entry);
    b += bytes(s.scratch) + bytes(s.dormant.flag);
    for (const auto& t : s.scratch)
        b += bytes(t.cross) + bytes(t.wake_corrections) + bytes(t.roused) + bytes(t.touching) +
             t.lanes.heap_bytes();
    return b;
}

}  // namespace conepen::dem
