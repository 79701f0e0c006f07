#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "dem/cell_grid.hpp"

namespace conepen::dem {

void build_neighbor_list(NeighborList& nl, const Particles& p, const Box& box, int threads) {
    const std::size_t n = p.size();
    const double skin = nl.skin;
    const CellGrid g = make_grid(p, box, nl.cutoff);

    const std::size_t max_id = n;
    const int nthreads = std::max(1, threads);
    // Each thread's partners as 2 j + (whether the pair touches now): sorted by j, and the
    // touching ones get the first history slots.
    std::vector<std::vector<std::int64_t>> part(nthreads);
    std::vector<std::int32_t> count(n, 0);
#pragma omp parallel num_threads(nthreads)
    {
        const int t = omp_get_thread_num();
        const std::size_t lo = n * t / nthreads, hi = n * (t + 1) / nthreads;
        auto& out = part[t];
        int cells[27];
        for (std::size_t i = lo; i < hi; ++i) {
            const int k = stencil(g, box, g.cell_of[i], cells);
            const std::int32_t idi = p.id[i];
            const bool frozen_i = p.frozen(i);
            const std::size_t before = out.size();
            for (int c = 0; c < k; ++c) {
                for (int m = g.cell_start[cells[c]]; m < g.cell_start[cells[c] + 1]; ++m) {
                    const int j = g.members[m];
                    if (p.id[j] <= idi) continue;
                    if (frozen_i && p.frozen(j)) continue;  // two grains held still
                    // Per pair: r_i + r_j + skin (the grid cell uses the largest pair).
                    const double reach = p.radius[i] + p.radius[j] + skin;
                    const double contact = p.radius[i] + p.radius[j];
                    const double d2 = norm2(box.delta(p.position[i], p.position[j]));
                    if (d2 < reach * reach)
                        out.push_back(2 * std::int64_t{j} + (d2 < contact * contact));
                }
            }
            // Sort partners of i by index for a reproducible, cache-friendly order.
            std::sort(out.begin() + before, out.end());
            count[i] = static_cast<std::int32_t>(out.size() - before);
        }
    }
    std::vector<std::int32_t> offset(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i];
    const auto pairs = static_cast<std::size_t>(offset[n]);

    // Each thread unpacks its own grains' entries (they start at offset[lo]) and counts those
    // that touch now, for the slots below.
    std::vector<std::int32_t> partner(pairs), partner_id(pairs);
    std::vector<std::uint8_t> touched(pairs);
    std::vector<std::int32_t> touching_in(static_cast<std::size_t>(nthreads), 0);
#pragma omp parallel num_threads(nthreads)
    {
        const int t = omp_get_thread_num();
        std::size_t k = static_cast<std::size_t>(offset[n * t / nthreads]);
        std::int32_t touching = 0;
        for (const std::int64_t packed : part[static_cast<std::size_t>(t)]) {
            const auto j = static_cast<std::int32_t>(packed >> 1);
            partner[k] = j;
            partner_id[k] = p.id[static_cast<std::size_t>(j)];
            touched[k++] = static_cast<std::uint8_t>(packed & 1);
            touching += static_cast<std::int32_t>(packed & 1);
        }
        touching_in[static_cast<std::size_t>(t)] = touching;
    }

    // The slots: the entries that touch now first, each group in entry order. Thread t's
    // entries [e0, e1) take their touching slots after the touching entries of the threads
    // before it, and their other slots after all the touching ones and the others before it.
    const std::int32_t all_touching =
        std::accumulate(touching_in.begin(), touching_in.end(), std::int32_t{0});
    std::vector<std::int32_t> slot(pairs);
#pragma omp parallel num_threads(nthreads)
    {
        const int t = omp_get_thread_num();
        const std::int32_t e0 = offset[n * t / nthreads], e1 = offset[n * (t + 1) / nthreads];
        std::int32_t next_touching =
            std::accumulate(touching_in.begin(), touching_in.begin() + t, std::int32_t{0});
        std::int32_t next_other = all_touching + (e0 - next_touching);
        for (std::int32_t k = e0; k < e1; ++k)
            slot[static_cast<std::size_t>(k)] =
                touched[static_cast<std::size_t>(k)] ? next_touching++ : next_other++;
    }

    // Carry histories over, straight into their new slots: old entries are grouped by owner id.
    // Entries without an old one keep the zero history; maybe_active follows what is carried.
    std::vector<ContactHistory> history(pairs);
    std::vector<std::uint8_t> maybe_active(pairs, 0);
    if (!nl.slot.empty()) {
        // Old owner ranges keyed by the owner's id (ids are dense in [0, N)).
        std::vector<std::int32_t> start(max_id + 1, 0), cnt(max_id, 0);
        const std::size_t m = nl.offset.size() - 1;
        CONEPEN_CHECK(m == nl.owner_id.size(), "neighbour list owner ids out of date");
        for (std::size_t o = 0; o < m; ++o) {
            start[nl.owner_id[o]] = nl.offset[o];
            cnt[nl.owner_id[o]] = nl.offset[o + 1] - nl.offset[o];
        }
#pragma omp parallel for schedule(static) num_threads(nthreads)
        for (std::size_t i = 0; i < n; ++i) {
            const std::int32_t idi = p.id[i];
            const int s = start[idi], e = s + cnt[idi];
            for (int k = offset[i]; k < offset[i + 1]; ++k) {
                for (int o = s; o < e; ++o) {
                    if (nl.partner_id[o] == partner_id[k]) {
                        const ContactHistory& h = nl.history_of(static_cast<std::size_t>(o));
                        history[static_cast<std::size_t>(slot[k])] = h;
                        maybe_active[k] = h.active();
                        break;
                    }
                }
            }
        }
    }
    nl.offset = std::move(offset);
    nl.partner = std::move(partner);
    nl.partner_id = std::move(partner_id);
    nl.slot = std::move(slot);
    nl.history_by_slot = std::move(history);
    nl.maybe_active = std::move(maybe_active);
    nl.owner_id.assign(p.id.begin(), p.id.end());
    nl.reference_position = p.position;
    ++nl.builds;
}

std::vector<ContactHistory> NeighborList::histories_in_entry_order() const {
    std::vector<ContactHistory> out(slot.size());
    for (std::size_t k = 0; k < slot.size(); ++k) out[k] = history_of(k);
    return out;
}

void NeighborList::set_histories_in_entry_order(std::vector<ContactHistory> h) {
    history_by_slot = std::move(h);
    slot.resize(history_by_slot.size());
    std::iota(slot.begin(), slot.end(), 0);
    refresh_maybe_active();
}

void build_partner_index(NeighborList& nl, std::size_t n) {
    nl.partner_offset.assign(n + 1, 0);
    for (const std::int32_t j : nl.partner) ++nl.partner_offset[static_cast<std::size_t>(j) + 1];
    std::partial_sum(nl.partner_offset.begin(), nl.partner_offset.end(), nl.partner_offset.begin());
    nl.partner_entry.resize(nl.partner.size());
    std::vector<std::int32_t> fill(nl.partner_offset.begin(), nl.partner_offset.end() - 1);
    for (std::size_t k = 0; k < nl.partner.size(); ++k)
        nl.partner_entry[static_cast<std::size_t>(
            fill[static_cast<std::size_t>(nl.partner[k])]++)] = static_cast<std::int32_t>(k);
}

bool needs_rebuild(const NeighborList& nl, const Particles& p, const Box& box) {
    if (nl.reference_position.size() != p.size()) return true;
    const double lim2 = 0.25 * nl.skin * nl.skin;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (norm2(box.delta(p.position[i], nl.reference_position[i])) > lim2) return true;
    return false;
}

}  // namespace conepen::dem
