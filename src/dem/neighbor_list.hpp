// Verlet neighbour list with a skin, built from a cell grid (linked cells).
//
// Pairs are stored once (a half list), each under the grain with the smaller id, in CSR form:
// the partners of grain i are partner[offset[i] .. offset[i+1]). Each entry carries its
// ContactHistory, which moves to the new list at every rebuild by grain id, so histories
// survive rebuilds, re-sorts and periodic wraps. The list is valid while no grain has moved
// more than skin/2 since the build; `needs_rebuild` checks that. A pair is listed when its
// gap is below the skin: |x_i - x_j| < r_i + r_j + skin.
//
// The histories are stored by slot, not by entry: entry k's is history_by_slot[slot[k]]. A
// build gives the entries that touch at the build the first slots, in entry order, and the
// others the rest. About a third of the listed pairs touch, and the force pass reads
// and writes only their 56-byte histories: in entry order those are spread over every listed
// pair's cache lines, in slot order they are one dense block. The layout changes no result.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/contact/contact_history.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

struct NeighborList {
    double skin = 0.0;                            // [m]
    double cutoff = 0.0;                          // 2 r_max + skin [m]
    std::vector<std::int32_t> offset;             // N + 1
    std::vector<std::int32_t> partner;            // particle index of the partner
    std::vector<std::int32_t> partner_id;         // id of the partner (for history transfer)
    std::vector<std::int32_t> owner_id;           // id of each owner at build time
    std::vector<ContactHistory> history_by_slot;  // see above
    std::vector<std::int32_t> slot;               // entry k's slot in history_by_slot
    // 1 where entry k's history may be non-zero (the pair touched at the last force pass), 0
    // where it is zero: lets the force pass skip the 56-byte history of the pairs that are not
    // touching. Invariant: maybe_active[k] == 0 implies history_of(k) is all zero.
    // refresh_maybe_active() restores it after anyone writes the histories directly.
    std::vector<std::uint8_t> maybe_active;
    std::vector<Vec3> reference_position;  // positions at the last build
    // With sleeping grains (dem/sleep.hpp): the entries where each grain is the partner, in CSR
    // form (entries partner_entry[partner_offset[i] .. partner_offset[i+1]) have partner i), so
    // that a grain finds all its pairs; empty otherwise. Derived from `partner`.
    std::vector<std::int32_t> partner_offset, partner_entry;
    std::int64_t builds = 0;

    std::size_t pairs() const { return partner.size(); }
    ContactHistory& history_of(std::size_t k) { return history_by_slot[slot[k]]; }
    const ContactHistory& history_of(std::size_t k) const { return history_by_slot[slot[k]]; }
    // The histories in entry order (a state file's layout), and setting them from it (each
    // entry in the slot of its own index).
    std::vector<ContactHistory> histories_in_entry_order() const;
    void set_histories_in_entry_order(std::vector<ContactHistory> h);
    void refresh_maybe_active() {
        maybe_active.resize(slot.size());
        for (std::size_t k = 0; k < slot.size(); ++k) maybe_active[k] = history_of(k).active();
    }
};

// Fills partner_offset and partner_entry for the current list of n grains.
void build_partner_index(NeighborList& nl, std::size_t n);

// Rebuilds `nl` for the current positions, carrying contact histories over by grain id.
void build_neighbor_list(NeighborList& nl, const Particles& p, const Box& box, int threads);

// True when some grain moved more than half the skin since the last build.
bool needs_rebuild(const NeighborList& nl, const Particles& p, const Box& box);

}  // namespace conepen::dem
