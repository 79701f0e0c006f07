// What a scene will hold in memory, known before anything is allocated, so that a scene too
// large for the machine is refused with its grain count instead of allocating until the
// kernel kills it.
//
//   grains  = psi A h / v_mean (the bed builder's own count, dem/bed.hpp); a sandpile: the
//             grains poured plus one layer of base grains, (box width / d)^2
//   bytes   = grains * (kEngineBytesPerGrain + frames * bytes per stored grain * 2)
// The engine's bytes per grain are its measured heap (engine_heap_bytes, as `conepen bench`
// reports it) with headroom for the denser neighbour lists of a compacted bed; the run file is
// assembled in memory (io/h5.hpp), its image and the copy that is written out: twice the
// frames' bytes, uncompressed (compression is not counted on).
#pragma once

#include <cstdint>
#include <cstddef>

#include "core/scene.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

// Heap bytes per grain that the estimate counts for the engine [bytes]. The measured heap of a
// settled bed is checked to stay below it (tests/dem/memory_estimate_test.cpp).
inline constexpr double kEngineBytesPerGrain = 1500.0;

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
