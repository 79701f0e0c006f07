// Verlet neighbour list with a skin, built from a cell grid (linked cells).
//
// Pairs are stored once (a half list), each under the grain with the smaller id, in CSR form:
// the partners of grain i are partner[offset[i] .. offset[i+1]). Each entry carries its
// ContactHistory, which moves to the new list at every rebuild by grain id, so histories
// survive rebuilds, re-sorts and periodic wraps. The list is valid while no grain has moved
// more than skin/2 since the build; `needs_rebuild` checks that. A pair is listed when its
// gap is below the skin: |x_i - x_j| < r_i + r_j + skin.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/contact/contact_history.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

struct NeighborList {
    double skin = 0.0;                     // [m]
    double cutoff = 0.0;                   // 2 r_max + skin [m]
    std::vector<std::int32_t> offset;      // N + 1
    std::vector<std::int32_t> partner;     // particle index of the partner
    std::vector<std::int32_t> partner_id;  // id of the partner (for history transfer)
    std::vector<std::int32_t> owner_id;    // id of each owner at build time
    std::vector<ContactHistory> history;
    // 1 where history[k] may be non-zero (the pair touched at the last force pass), 0 where it
    // is zero: lets the force pass skip the 56-byte history of the pairs that are not touching.
    // Invariant: maybe_active[k] == 0 implies history[k] is all zero. refresh_maybe_active()
    // restores it after anyone writes `history` directly (a list build, a state file).
    std::vector<std::uint8_t> maybe_active;
    std::vector<Vec3> reference_position;  // positions at the last build
    // With sleeping grains (dem/sleep.hpp): the entries where each grain is the partner, in CSR
    // form (entries partner_entry[partner_offset[i] .. partner_offset[i+1]) have partner i), so
    // that a grain finds all its pairs; empty otherwise. Derived from `partner`.
    std::vector<std::int32_t> partner_offset, partner_entry;
    std::int64_t builds = 0;

    std::size_t pairs() const { return partner.size(); }
    void refresh_maybe_active() {
        maybe_active.resize(history.size());
        for (std::size_t k = 0; k < history.size(); ++k) maybe_active[k] = history[k].active();
    }
};

// Fills partner_offset and partner_entry for the current list of n grains.
void build_partner_index(NeighborList& nl, std::size_t n);

// Rebuilds `nl` for the current positions, carrying contact histories over by grain id.
void build_neighbor_list(NeighborList& nl, const Particles& p, const Box& box, int threads);

// True when some grain moved more than half the skin since the last build.
bool needs_rebuild(const NeighborList& nl, const Particles& p, const Box& box);

}  // namespace conepen::dem
