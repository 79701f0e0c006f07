// What a scene will hold in memory, known before anything is allocated, so that a scene too
// large for the machine is refused with its grain count instead of allocating until the
// kernel kills it.
//
//   grains  = psi A h / v_mean (the bed builder's own count, dem/bed.hpp); a sandpile: the
//             grains poured plus one layer of base grains, (box width / d)^2
//   bytes   = grains * (engine + max(2 engine, 2 frames stored))
// engine: kEngineBytesPerGrain, the engine's heap per grain (engine_heap_bytes, as `conepen
// bench` reports it) with headroom; files are built in memory (io/h5.hpp) and copied once to be
// written, so a checkpoint adds twice the state (which holds the engine's arrays: about its
// heap) and the run file's assembly twice its frames (`stored` bytes per grain each,
// uncompressed: compression is not counted on). The two never overlap: the checkpoint's image
// is freed before the run file is assembled.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/scene.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

// Heap bytes per grain that the estimate counts for the engine [bytes]. The measured heap of a
// settled bed and of a push is checked to stay below it (tests/dem/memory_estimate_test.cpp
// prints it: about 840 on its 1100-grain bed, one thread).
inline constexpr double kEngineBytesPerGrain = 1000.0;

struct MemoryEstimate {
    std::int64_t grains = 0;
    std::int64_t frames = 0;  // frames the run file will hold
    double bytes = 0.0;       // [bytes]
};

MemoryEstimate estimate_memory(const Scene& sc);

// The heap bytes the engine holds now (grains, neighbour list, contact histories, the
// threads' scratch) [bytes].
std::size_t engine_heap_bytes(const System& s);

}  // namespace conepen::dem
