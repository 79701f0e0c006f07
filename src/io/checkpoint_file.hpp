// Checkpoints of a running `conepen simulate`: the folder RUN.h5.checkpoint/ beside the run.
//
// Why a sidecar folder and not the run file itself: HDF5 is not crash-safe while a file is
// open for writing (its metadata lives in a cache; a kill -9 between two flushes can leave the
// whole file unreadable), so whatever must survive a crash is never in a file that is open.
// Each piece is built in memory and written to NAME.partial, flushed to disk (fsync) and renamed
// into place (core/atomic_file.hpp), which on POSIX replaces the old version atomically:
//   state.h5           the checkpoint proper: the whole System (io/engine_state), the settling's
//                      state while the bed settles, the bed report, the penetration loop's
//                      state, the series so far, how many frames were written, and what it
//                      belongs to (resolved scene, threads, version)
//   frame_NNNNNN.h5    one file per frame, written when the run passes its depth or time
// A frame is in place before any state.h5 that counts it, so the last state.h5 always finds
// its frames; frames past its count (written after it) are written again on resume, with the
// same content. The run file RUN.h5 is assembled from the folder when the run finishes
// (in memory, then RUN.h5.partial, fsync, rename, fsync of the folder), and only then is the
// folder removed.
#pragma once

#include <cstdint>
#include <string>

#include "core/scene.hpp"
#include "dem/sandpile.hpp"
#include "dem/scene_setup.hpp"
#include "dem/system.hpp"
#include "io/frame.hpp"
#include "io/run_file.hpp"

namespace conepen {

// 2: the push state keeps the running peak overlap and the count of frozen grains.
// 3: and the count of released grains (required since far-field release); the state keeps
//    the threads' blocks of the last list build (io/engine_state.cpp).
// 4: checkpoints while the bed settles: the phases "deposition" and "relaxation" and the
//    group /preparation (the settling's state); of sandpile runs: the phase "sandpile" and
//    the group /sandpile (the pour's state).
// 5: the bed group keeps steps_loaded (settling steps that came from the bed cache).
// 6: the bed group keeps the source_* of a given bed (scene key bed.grains).
// 7: the push state keeps the sleep checks and the sum of the shares asleep (dem/sleep.hpp);
//    the engine state, the sleeping grains' arrays.
// 8: the sandpile state keeps its sleep checks and the sum of the shares asleep too.
inline constexpr int kCheckpointFormatVersion = 8;

// Everything of a run in progress but the System (which travels beside it).
struct Checkpoint {
    std::string scene_toml;       // the resolved scene it belongs to
    int threads = 1;              // thread count of the run (bitwise results need the same)
    std::string conepen_version;  // of the binary that wrote it
    std::string git_commit;
    // "deposition", "relaxation": the bed settles (`preparation` says how far); "bed": bed
    // ready, push not begun; "penetration"; "sandpile": a pile is poured (`sandpile`)
    std::string phase = "bed";
    double wall_s = 0;  // wall time spent before this checkpoint [s]
    dem::BedPreparationState preparation;
    dem::SandpileState sandpile;
    dem::BedReport bed;
    std::int64_t bed_steps_loaded = 0;  // of bed's settling steps, those loaded from the cache
    dem::PenetrationState penetration;
    Series series;
    std::int64_t frames = 0;  // frame_000000 .. frame_{frames-1} are in place
};

// RUN.h5 -> RUN.h5.checkpoint
std::string checkpoint_dir(const std::string& run_path);
bool has_checkpoint(const std::string& dir);  // dir/state.h5 exists

// Writes dir/state.h5 atomically (partial file, fsync, rename); WriteFailure when the disk
// refuses it, leaving the previous state.h5 as it was.
void save_checkpoint(const std::string& dir, const Checkpoint& c, const dem::System& s);
// The checkpoint without the System (to check what it belongs to before loading it).
// Throws InputError naming the file when it is unreadable or not a conepen checkpoint.
Checkpoint read_checkpoint_header(const std::string& dir);
// The whole checkpoint; `s` must come from system_for_scene of the same scene.
Checkpoint load_checkpoint(const std::string& dir, dem::System& s);
// The same without its frames, which need not be there (a copy of state.h5 alone, to bench).
Checkpoint load_checkpoint_state(const std::string& dir, dem::System& s);

void save_checkpoint_frame(const std::string& dir, std::int64_t index, const Frame& f);
Frame load_checkpoint_frame(const std::string& dir, std::int64_t index);

void remove_checkpoint(const std::string& dir);

}  // namespace conepen
