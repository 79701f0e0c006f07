// `conepen import-liggghts DECK -o PILE.h5` for a sandpile deck (io/liggghts_sandpile_deck.hpp):
// the final pile LIGGGHTS poured, as a conepen sandpile run file (study/simulate_sandpile.hpp's
// layout: /scene, /bed with the pile's counts and timings, /frames/000000 with base and pile in
// conepen's ids, /provenance, and /sandpile with phi fitted by the same code as conepen's piles).
//
// Checked, each failure an InputError naming the file (and line) and the value: the run ended
// (`conepen: done` in screen.txt, no `conepen: failed`), it poured every grain, the dump holds
// ids 1 .. base + grains, and the base in the dump is conepen's base for the scene (radius and
// position of every grain within the dump's rounding): held still and the same lattice.
#pragma once

#include <cstdint>
#include <string>

#include "io/liggghts_import.hpp"

namespace conepen::study {

struct SandpileImportReport {
    std::int64_t base_grains = 0, poured = 0;
    double phi = 0.0, se = 0.0;  // [rad]; NaN unless the fit succeeded
    std::string fit_status;
    bool settled = false;
    double max_base_shift = 0.0;  // largest distance of a base grain from conepen's place [m]
};

// The caller holds the run's lock.
SandpileImportReport import_liggghts_sandpile(const std::string& deck_dir, const DeckManifest& m,
                                              const std::string& out_path);

}  // namespace conepen::study
