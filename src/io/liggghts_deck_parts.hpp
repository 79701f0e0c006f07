// Pieces shared by conepen's LIGGGHTS 3.8 decks: the penetration and bed deck
// (io/liggghts_deck.cpp) and the sandpile deck (io/liggghts_sandpile_deck.cpp). The contact
// model, the material fixes and the run script are written by one function each, so that both
// decks run the same LIGGGHTS law as conepen's [contact] choice.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/scene.hpp"
#include "io/liggghts_contact.hpp"
#include "io/liggghts_deck.hpp"

namespace conepen::deck_parts {

// `model hertz tangential history [rolling_friction epsd3]`: [contact] rolling = "none" leaves
// LIGGGHTS's rolling resistance out; "epsd3" and "jiang" (which LIGGGHTS-PUBLIC lacks) take epsd3.
std::string model(const Scene& scene);
bool rolls(const Scene& scene);
inline constexpr const char* kDumpColumns = "id type radius x y z vx vy vz omegax omegay omegaz";

// InputError naming the option, its value and the allowed range.
void check_options(const DeckOptions& o);
// LIGGGHTS wants seeds that are primes above 10000: the first prime >= n.
std::uint64_t next_prime(std::uint64_t n);
// Steps covering `time` (at least one) [-].
std::int64_t steps_for(double time, double dt);
// A number for the deck: 10 significant digits.
std::string g(double v);

// fix property/global for atom types 1 (grains, the floor) and 2 (the cone).
std::string material_fixes(const LiggghtsMaterial& mat, bool friction_only, bool rolling);
// The comment lines on the parameter mapping (conepen -> LIGGGHTS) and its known differences.
std::string contact_mapping_comment(const Scene& scene, const LiggghtsMaterial& fin);
// Runs chunks of `chunk` steps until ke_grain drops below the threshold, at most `max_chunks`.
std::string settle_loop(const std::string& name, std::int64_t chunk, std::int64_t max_chunks,
                        double ke_threshold);
// run.sh: mpirun (--allow-run-as-root as root) of in.cone, screen output to screen.txt.
std::string run_script(const DeckOptions& o);
void write_text(const std::filesystem::path& path, const std::string& text);
// Creates a temporary sibling of `dir`, lets `fill` write the deck into it and renames it into
// place; on any failure the sibling is removed and nothing is left. InputError when `dir`
// exists (unless overwrite) or its parent does not.
void write_deck_folder(const std::string& dir, bool overwrite,
                       const std::function<void(const std::filesystem::path&)>& fill);

}  // namespace conepen::deck_parts
