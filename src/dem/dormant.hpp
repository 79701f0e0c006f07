// Dormant grains: the sleepers (dem/sleep.hpp) that no pass of a step needs to visit at all.
//
// A sleeping grain whose listed partners are all asleep, which is off the floor and which the
// cone cannot reach before a given step, has a net force that stays exactly its initial load
//   F_i = m_i g + K_i,  T_i = K_t,i
// (its pairs with sleeping partners are in K, it has no wall contact), so it cannot wake, and
// nothing it does changes any other grain. advance() marks such grains when it starts and when
// it rebuilds the list, and the kick-drift, the pair screening, the wall pass and the wake check
// then skip them; at bed scale most sleepers are dormant, and the step costs only the grains
// still moving and their sleeping rim. The marks change no bit of a run: a dormant grain's
// force and torque are written as its initial load when it is marked, and the passes that skip
// it would have written or added exactly that (tests/dem/sleep_test.cpp holds it, with every
// observable, on one and two threads).
//
// A grain stops being dormant as soon as one of its listed partners wakes: the thread that
// wakes the partner notes it (ThreadScratch::roused), and each thread clears the marks in its
// own drift range behind a barrier, before the next drift reads them. The cone's reach is
// checked with the grain's radius grown by the distance the cone can travel before the
// marks' horizon (|v_cone| dt steps); the marks are dropped when advance() returns, so between
// calls a System carries none and can be edited freely.
#pragma once

#include <cstdint>
#include <cstring>

#include "dem/system.hpp"

namespace conepen::dem {

// Runs of fewer steps than this are not worth a marking pass (a pass over every listed pair).
inline constexpr std::int64_t kMinDormantSteps = 8;

// Marks the dormant grains for the steps up to s.step + steps (between steps, or in a rebuild
// after the drift), writing their initial loads. Marks nothing, and holds no flags, unless
// sleeping and DormantGrains::enabled are on and the list and the sleep arrays fit the grains.
void mark_dormant(System& s, std::int64_t steps);

// Drops every mark (advance()'s end, before a rebuild reorders the grains).
void drop_dormant(System& s);

// Thread t of nt, behind the barrier after wake_disturbed: the grains the threads noted as
// roused (a listed partner woke) are no longer dormant, for those in t's drift range.
void rouse_dormant(System& s, int t, int nt);

// The flags of the dormant grains, or nullptr while none are marked.
inline const std::uint8_t* dormant_flags(const System& s) {
    return s.dormant.flag.empty() ? nullptr : s.dormant.flag.data();
}

// The first grain in [i, end) that is not dormant, or end; i itself while none are marked.
// Skips eight flags a word at a time: at bed scale the dormant grains come in long runs.
inline std::size_t next_live(const std::uint8_t* dormant, std::size_t i, std::size_t end) {
    if (!dormant) return i;
    constexpr std::uint64_t kAllDormant = 0x0101010101010101ULL;
    while (i < end && dormant[i]) {
        if (i + 8 <= end) {
            std::uint64_t w;
            std::memcpy(&w, dormant + i, 8);
            if (w == kAllDormant) {
                i += 8;
                continue;
            }
        }
        ++i;
    }
    return i < end ? i : end;
}

}  // namespace conepen::dem
