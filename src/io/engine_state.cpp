#include "io/engine_state.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "io/h5.hpp"

namespace conepen {

namespace {

using dem::ContactHistory;
using dem::Vec3;

static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(ContactHistory) == 7 * sizeof(double));

template <class T>
std::vector<double> flat(const std::vector<T>& v) {
    std::vector<double> out(v.size() * sizeof(T) / sizeof(double));
    if (!v.empty()) std::memcpy(out.data(), v.data(), out.size() * sizeof(double));
    return out;
}
template <class T>
void unflat(const std::vector<double>& in, std::vector<T>& v) {
    v.resize(in.size() * sizeof(double) / sizeof(T));
    if (!v.empty())
        std::memcpy(static_cast<void*>(v.data()), in.data(), in.size() * sizeof(double));
}
template <class I>
std::vector<std::int64_t> widen(const std::vector<I>& v) {
    return {v.begin(), v.end()};
}
template <class I>
void narrow(const std::vector<std::int64_t>& in, std::vector<I>& v) {
    v.assign(in.begin(), in.end());
}

}  // namespace

void write_state(hid_t g, const dem::System& s, bool compress) {
    const dem::Particles& p = s.particles;
    h5::write_ints(g, "id", widen(p.id), "1", compress);
    h5::write_doubles(g, "radius", p.radius, 1, "m", compress);
    h5::write_doubles(g, "inv_mass", p.inv_mass, 1, "1/kg", compress);
    h5::write_doubles(g, "inv_inertia", p.inv_inertia, 1, "1/(kg m^2)", compress);
    h5::write_doubles(g, "position", flat(p.position), 3, "m", compress);
    h5::write_doubles(g, "velocity", flat(p.velocity), 3, "m/s", compress);
    h5::write_doubles(g, "omega", flat(p.omega), 3, "rad/s", compress);
    h5::write_doubles(g, "force", flat(p.force), 3, "N", compress);
    h5::write_doubles(g, "torque", flat(p.torque), 3, "N m", compress);
    // Histories: shear [m] x3, roll [rad] x3, twist [rad].
    const std::string history_units = "m m m rad rad rad rad";
    h5::write_doubles(g, "floor_history", flat(p.floor_history), 7, history_units, compress);
    h5::write_doubles(g, "cone_history", flat(p.cone_history), 7, history_units, compress);
    if (p.sleeping_on()) {  // sleeping grains (dem/sleep.hpp)
        h5::write_ints(g, "sleep_state", widen(p.sleep_state), "1", compress);
        h5::write_ints(g, "quiet_checks", widen(p.quiet_checks), "1", compress);
        h5::write_doubles(g, "sleep_anchor", flat(p.sleep_anchor), 3, "m", compress);
        h5::write_doubles(g, "kept_force", flat(p.kept_force), 3, "N", compress);
        h5::write_doubles(g, "kept_torque", flat(p.kept_torque), 3, "N m", compress);
    }
    const dem::NeighborList& nl = s.neighbors;
    h5::write_ints(g, "list_offset", widen(nl.offset), "1", compress);
    h5::write_ints(g, "list_partner", widen(nl.partner), "1", compress);
    h5::write_ints(g, "list_partner_id", widen(nl.partner_id), "1", compress);
    h5::write_ints(g, "list_owner_id", widen(nl.owner_id), "1", compress);
    h5::write_doubles(g, "list_history", flat(nl.histories_in_entry_order()), 7, history_units,
                      compress);
    h5::write_doubles(g, "list_reference_position", flat(nl.reference_position), 3, "m", compress);
    h5::write_attr(g, "list_builds", nl.builds);
    h5::write_attr(g, "list_skin", nl.skin);
    h5::write_attr(g, "list_cutoff", nl.cutoff);
    h5::write_attr(g, "time", s.time);
    h5::write_attr(g, "step", s.step);
    h5::write_attr(g, "dt", s.dt);
    h5::write_attr(g, "cone_tip_z", s.cone.tip_z);
    h5::write_attr(g, "cone_active", static_cast<std::int64_t>(s.cone.active));
    h5::write_attr(g, "box_z_max", s.box.z_max);
    // Observables of the last force evaluation (progress lines read them before the next step).
    h5::write_doubles(g, "last_cone_force",
                      {s.last.cone_force.x, s.last.cone_force.y, s.last.cone_force.z}, 1, "N");
    h5::write_doubles(g, "last_floor_force",
                      {s.last.floor_force.x, s.last.floor_force.y, s.last.floor_force.z}, 1, "N");
    h5::write_attr(g, "last_contact_count", s.last.contact_count);
    h5::write_attr(g, "last_max_overlap_ratio", s.last.max_overlap_ratio);
    // The threads' blocks of the last list build: they set the order of the sums, and their
    // weights (the contacts then) are not in the list, so a resumed run must not recompute them.
    if (!s.block_start.empty())
        h5::write_ints(g, "thread_blocks", widen(s.block_start), "1", compress);
    if (!s.frozen_load.empty()) {  // far-field freezing, by grain id
        h5::write_doubles(g, "frozen_load", flat(s.frozen_load), 3, "N", compress);
        h5::write_ints(g, "frozen_rebase", widen(s.frozen_rebase), "1", compress);
    }
}

void read_state(hid_t g, dem::System& s) {
    dem::Particles& p = s.particles;
    narrow(h5::read_ints(g, "id"), p.id);
    p.radius = h5::read_doubles(g, "radius");
    p.inv_mass = h5::read_doubles(g, "inv_mass");
    p.inv_inertia = h5::read_doubles(g, "inv_inertia");
    unflat(h5::read_doubles(g, "position"), p.position);
    unflat(h5::read_doubles(g, "velocity"), p.velocity);
    unflat(h5::read_doubles(g, "omega"), p.omega);
    unflat(h5::read_doubles(g, "force"), p.force);
    unflat(h5::read_doubles(g, "torque"), p.torque);
    unflat(h5::read_doubles(g, "floor_history"), p.floor_history);
    unflat(h5::read_doubles(g, "cone_history"), p.cone_history);
    p.refresh_wall_touching();
    p.sleep_state.clear();
    p.quiet_checks.clear();
    p.sleep_anchor.clear();
    p.kept_force.clear();
    p.kept_torque.clear();
    if (h5::exists(g, "sleep_state")) {
        narrow(h5::read_ints(g, "sleep_state"), p.sleep_state);
        narrow(h5::read_ints(g, "quiet_checks"), p.quiet_checks);
        unflat(h5::read_doubles(g, "sleep_anchor"), p.sleep_anchor);
        unflat(h5::read_doubles(g, "kept_force"), p.kept_force);
        unflat(h5::read_doubles(g, "kept_torque"), p.kept_torque);
        if (p.sleep_state.size() != p.id.size() || p.kept_force.size() != p.id.size() ||
            p.quiet_checks.size() != p.id.size() || p.kept_torque.size() != p.id.size() ||
            p.sleep_anchor.size() != p.id.size())
            throw RuntimeFailure("state: sleep arrays differ in length from the grains");
    }
    const std::size_t n = p.id.size();
    if (p.radius.size() != n || p.position.size() != n || p.force.size() != n ||
        p.cone_history.size() != n)
        throw RuntimeFailure("state: grain arrays differ in length");
    dem::NeighborList& nl = s.neighbors;
    narrow(h5::read_ints(g, "list_offset"), nl.offset);
    narrow(h5::read_ints(g, "list_partner"), nl.partner);
    narrow(h5::read_ints(g, "list_partner_id"), nl.partner_id);
    narrow(h5::read_ints(g, "list_owner_id"), nl.owner_id);
    std::vector<dem::ContactHistory> history;
    unflat(h5::read_doubles(g, "list_history"), history);
    nl.set_histories_in_entry_order(std::move(history));
    unflat(h5::read_doubles(g, "list_reference_position"), nl.reference_position);
    // Files of earlier versions also hold list_r_eff, list_sqrt_m_eff and list_inv_r_min,
    // which the force pass now computes from the radii and masses: not read.
    nl.builds = h5::read_attr_int(g, "list_builds");
    nl.skin = h5::read_attr_double(g, "list_skin");
    nl.cutoff = h5::read_attr_double(g, "list_cutoff");
    s.time = h5::read_attr_double(g, "time");
    s.step = h5::read_attr_int(g, "step");
    s.dt = h5::read_attr_double(g, "dt");
    s.cone.tip_z = h5::read_attr_double(g, "cone_tip_z");
    s.cone.active = h5::read_attr_int(g, "cone_active") != 0;
    s.box.z_max = h5::read_attr_double(g, "box_z_max");
    if (h5::exists(g, "last_cone_force")) {
        const auto c = h5::read_doubles(g, "last_cone_force");
        const auto f = h5::read_doubles(g, "last_floor_force");
        if (c.size() != 3 || f.size() != 3) throw RuntimeFailure("state: bad last_*_force");
        s.last.cone_force = {c[0], c[1], c[2]};
        s.last.floor_force = {f[0], f[1], f[2]};
        s.last.contact_count = h5::read_attr_int(g, "last_contact_count");
        s.last.max_overlap_ratio = h5::read_attr_double(g, "last_max_overlap_ratio");
    }
    s.block_start.clear();  // absent (older files, one thread): the next step balances anew
    if (h5::exists(g, "thread_blocks")) {
        narrow(h5::read_ints(g, "thread_blocks"), s.block_start);
        if (s.block_start.size() < 2 || s.block_start.front() != 0 || s.block_start.back() != n ||
            !std::is_sorted(s.block_start.begin(), s.block_start.end()))
            throw RuntimeFailure("state: thread_blocks do not split the grains");
    }
    s.frozen_load.clear();
    s.frozen_rebase.clear();
    if (h5::exists(g, "frozen_load")) {
        unflat(h5::read_doubles(g, "frozen_load"), s.frozen_load);
        narrow(h5::read_ints(g, "frozen_rebase"), s.frozen_rebase);
        if (s.frozen_load.size() != n || s.frozen_rebase.size() != n)
            throw RuntimeFailure("state: frozen_load / frozen_rebase do not match the grains");
    }
}

void write_settle(hid_t g, const std::string& prefix, const dem::SettleResult& r) {
    h5::write_attr(g, prefix + "_time", r.time);
    h5::write_attr(g, prefix + "_steps", r.steps);
    h5::write_attr(g, prefix + "_ke_per_grain", r.kinetic_energy_per_grain);
    h5::write_attr(g, prefix + "_converged", static_cast<std::int64_t>(r.converged));
}

dem::SettleResult read_settle(hid_t g, const std::string& prefix) {
    dem::SettleResult r;
    r.time = h5::read_attr_double(g, prefix + "_time");
    r.steps = h5::read_attr_int(g, prefix + "_steps");
    r.kinetic_energy_per_grain = h5::read_attr_double(g, prefix + "_ke_per_grain");
    r.converged = h5::read_attr_int(g, prefix + "_converged") != 0;
    return r;
}

namespace {
// The state file at `path` opened read-only, or no handle when it does not open intact (its
// heaps' checksums included): a cache miss, the state is made anew.
h5::Handle open_intact(const std::string& path) {
    try {
        return h5::open_read_only(path);
    } catch (const InputError&) {
        return {};
    }
}
}  // namespace

void save_state_file(const std::string& path, const dem::System& s, const std::string& key,
                     const dem::SettleResult& settled) {
    h5::MemoryFile f;
    h5::write_attr(f.get(), "format", std::string("conepen-state"));
    h5::write_attr(f.get(), "key", key);
    write_settle(f.get(), "settled", settled);
    write_state(h5::create_group(f.get(), "state").get(), s);
    f.commit_to(path);
}

std::optional<dem::SettleResult> read_state_file_settling(const std::string& path,
                                                          const std::string& key) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    h5::Handle f = open_intact(path);
    if (!f.valid() || !h5::has_attr(f.get(), "key") ||
        h5::read_attr_string(f.get(), "key") != key || !h5::has_attr(f.get(), "settled_time"))
        return std::nullopt;
    return read_settle(f.get(), "settled");
}

bool load_state_file(const std::string& path, dem::System& s, const std::string& key,
                     dem::SettleResult* settled) {
    if (!std::filesystem::exists(path)) return false;
    h5::Handle f = open_intact(path);
    if (!f.valid() || !h5::has_attr(f.get(), "key") ||
        h5::read_attr_string(f.get(), "key") != key || !h5::has_attr(f.get(), "settled_time"))
        return false;
    h5::Handle g = h5::open_group(f.get(), "state");
    read_state(g.get(), s);
    if (settled) *settled = read_settle(f.get(), "settled");
    return true;
}

}  // namespace conepen
