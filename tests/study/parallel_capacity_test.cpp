// The machine probe of `conepen bench` (study/parallel_capacity.hpp): the work is really done
// (not dropped by the compiler), and two threads cannot do more than twice the work of one.
#include "study/parallel_capacity.hpp"

#include <gtest/gtest.h>

namespace conepen::study {
namespace {

TEST(ParallelCapacity, DoesTheWorkAndStaysWithinTwoCores) {
    const ParallelCapacity c = measure_parallel_capacity(1);
    // 2e7 steps of eight multiply-add chains: at least 10 ms on any core of today (a dropped
    // loop takes microseconds).
    EXPECT_GT(c.one_thread_s, 0.01);
    EXPECT_GT(c.two_threads_s, 0.01);
    EXPECT_NEAR(c.capacity, 2.0 * c.one_thread_s / c.two_threads_s, 1e-12);
    // Two threads share at most two cores; the 15 % above 2 is for timer noise and a clock that
    // runs two busy cores faster than one. A loaded machine gives less, down to 1 or below.
    EXPECT_GT(c.capacity, 0.0);
    EXPECT_LT(c.capacity, 2.3);
}

}  // namespace
}  // namespace conepen::study
