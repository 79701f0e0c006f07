// Export of a kind = "sandpile" scene as a LIGGGHTS 3.8 deck that pours the pile with conepen's
// own protocol (dem/sandpile.hpp), as closely as LIGGGHTS allows.
//
// write_liggghts_sandpile_deck(scene, dir, options, inputs) writes into `dir`:
//   in.cone            the input script (its comments say where it departs from conepen)
//   seeds.txt          one prime per insertion, read by a file-style variable
//   run.sh, scene.toml as for every deck (io/liggghts_deck.hpp)
//   conepen_deck.json  kind "sandpile": dt, grains, the base, the axis, the pile dump's name
//   pile.txt           filled at run time: the final pile, base included (dump custom, by id)
// The deck:
//   - creates conepen's rough base grain by grain (ids 1..B, conepen's ids 0..B-1) and holds it
//     with fix freeze, which LIGGGHTS's pair style knows: a contact with a frozen grain is
//     damped with the moving grain's own mass (m_eff = m_i), as conepen damps it. epsd3's
//     rolling dashpot, though, takes 1.4 (m_i r_i^2)(m_j r_j^2) / (m_i r_i^2 + m_j r_j^2) with
//     the real masses, where conepen takes the wall's 1.4 m_i r_i^2: the base grains get a
//     density kBaseDensityFactor times the material's, which brings LIGGGHTS to conepen's
//     value within 1 / kBaseDensityFactor (they are frozen: their mass enters nothing else).
//   - pours in chunks of conepen's insertion interval (SandpileProtocol::insert_every): at the
//     start of each, the grains due by then (floor(rate t) + 1 - poured) go into a freshly
//     created cylinder region and insert/rate/region whose bottom is max(z0, pile top + drop
//     height), the pile top measured as conepen measures it (resting grains within 2 inlet radii
//     of the axis, below the inlet). conepen lifts its inlet at the very same instants, so the
//     drop height follows the same staircase in both engines.
//   - settles in conepen's chunks until the mean KE (translational + rotational) per poured
//     grain is below kinetic_energy_per_grain, after at least SandpileProtocol::min_settle_time,
//     or max_settle_time has passed; then dumps the pile.
// Files go to a temporary sibling first and are renamed into place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "dem/sandpile.hpp"
#include "io/liggghts_deck.hpp"

namespace conepen {

// LIGGGHTS's base grains are this much denser than the material (see the top of this file).
inline constexpr double kBaseDensityFactor = 1e6;

// What the deck is built from: conepen's protocol for the scene and its base.
struct SandpileDeckInputs {
    dem::SandpileProtocol protocol;
    std::int64_t grains = 0;              // grains to pour [-]
    double box_width = 0;                 // periodic x and y [m]
    double box_height = 0;                // conepen's z_max [m]
    double skin = 0;                      // neighbour skin [m]
    double kinetic_energy_per_grain = 0;  // [J]
    double max_settle_time = 0;           // [s]
    std::vector<double> base_radius;      // [m], in conepen's id order
    std::vector<double> base_position;    // [m], B x 3
};

// The numbers the script uses beyond the inputs.
struct SandpileDeckPlan {
    std::int64_t max_pour_chunks = 0;    // the pour gives up after this many chunks
    std::int64_t max_settle_checks = 0;  // settling checks until max_settle_time
    std::string pile_file = "pile.txt";
    std::string seeds_file = "seeds.txt";
};

SandpileDeckPlan plan_liggghts_sandpile_deck(const SandpileDeckInputs& in);
// The text of in.cone.
std::string liggghts_sandpile_script(const Scene& scene, const DeckOptions& options,
                                     const SandpileDeckInputs& in, const SandpileDeckPlan& plan);
// Writes the deck; InputError for bad options or inputs, or an existing `dir` without overwrite.
SandpileDeckPlan write_liggghts_sandpile_deck(const Scene& scene, const std::string& dir,
                                              const DeckOptions& options,
                                              const SandpileDeckInputs& in);

}  // namespace conepen
