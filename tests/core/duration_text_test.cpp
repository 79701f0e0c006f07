// format_duration rounds to the unit it shows before splitting: no "60 s" in any field;
// remaining_seconds extrapolates the rate since the work (re)started.
#include "core/duration_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace conepen {
namespace {

TEST(DurationText, EachUnitRoundsBeforeItIsSplit) {
    EXPECT_EQ(format_duration(0), "0 s");
    EXPECT_EQ(format_duration(42.4), "42 s");
    EXPECT_EQ(format_duration(59.4), "59 s");
    EXPECT_EQ(format_duration(59.6), "1 min 00 s");
    EXPECT_EQ(format_duration(1739.6), "29 min 00 s");  // once "28 min 60 s"
    EXPECT_EQ(format_duration(1742), "29 min 02 s");
    EXPECT_EQ(format_duration(3599.4), "59 min 59 s");
    EXPECT_EQ(format_duration(3599.6), "1 h 00 min");
    EXPECT_EQ(format_duration(3 * 3600 + 5 * 60 + 29), "3 h 05 min");
    EXPECT_EQ(format_duration(3 * 3600 + 59 * 60 + 31), "4 h 00 min");
    EXPECT_EQ(format_duration(1e20), "2.78e+16 h");
}

TEST(DurationText, NegativeAndNonFiniteSayNothing) {
    EXPECT_EQ(format_duration(-1), "--");
    EXPECT_EQ(format_duration(std::nan("")), "--");
    EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "--");
}

// The rate is that since the first fraction seen: a run resumed at 40 % that reached 50 % in
// 100 s has 500 s left, not the 100 s that crediting the 50 % to those 100 s would give.
TEST(DurationText, RemainingTimeComesFromTheRateSinceTheStart) {
    EXPECT_DOUBLE_EQ(remaining_seconds(0.0, 0.25, 60.0), 180.0);
    EXPECT_DOUBLE_EQ(remaining_seconds(0.4, 0.5, 100.0), 500.0);
    EXPECT_DOUBLE_EQ(remaining_seconds(0.4, 1.0, 100.0), 0.0);
    EXPECT_DOUBLE_EQ(remaining_seconds(1.0, 1.0, 0.0), 0.0);      // resumed at its end: done
    EXPECT_TRUE(std::isnan(remaining_seconds(0.4, 0.4, 100.0)));  // nothing done yet
    EXPECT_EQ(format_duration(remaining_seconds(0.3, 0.3, 5.0)), "--");
}

}  // namespace
}  // namespace conepen
