// The memory estimate that `simulate` checks before allocating (dem/memory_estimate.hpp): its
// grain count is the bed builder's, and its bytes per grain cover what the engine really holds
// on a settled bed and through a push (grains, neighbour list, contact histories, scratch).
#include "dem/memory_estimate.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "dem/scene_setup.hpp"
#include "small_bed.hpp"

namespace conepen::dem {
namespace {

TEST(MemoryEstimate, CountsTheBedsGrainsAndCoversTheEnginesHeapThroughAPush) {
    testing::SmallBed spec;
    spec.width = "80 mm";  // about 1100 grains: the bulk dominates over the surface
    testing::Prepared p = testing::prepared(spec);
    const MemoryEstimate e = estimate_memory(p.scene);
    EXPECT_EQ(e.grains, p.bed.grains);  // the same count the bed was built with
    EXPECT_EQ(e.frames, 1);             // the end state only: the scene asks for no frames
    const double settled = static_cast<double>(engine_heap_bytes(p.system)) / p.bed.grains;
    run_penetration(p.system, p.scene, p.bed, {}, {});
    const double pushed = static_cast<double>(engine_heap_bytes(p.system)) / p.bed.grains;
    std::printf(
        "engine heap: %.0f bytes/grain settled, %.0f after the push (estimate counts "
        "%.0f)\n",
        settled, pushed, kEngineBytesPerGrain);
    EXPECT_LT(settled, kEngineBytesPerGrain);
    EXPECT_LT(pushed, kEngineBytesPerGrain);
    // One frame of 88 bytes a grain (id, radius, position, velocity, angular velocity) weighs
    // less than a checkpoint's image and its copy, which the estimate then counts.
    EXPECT_NEAR(e.bytes, e.grains * 3.0 * kEngineBytesPerGrain, 1.0);
}

}  // namespace
}  // namespace conepen::dem
