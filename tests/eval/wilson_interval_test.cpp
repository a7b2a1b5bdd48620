#include "eval/wilson_interval.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tango::eval {
namespace {

TEST(WilsonInterval, MatchesTabulatedValues) {
  // 8 of 10: the textbook 95 % Wilson interval is [0.4902, 0.9433] (centre 0.7167, not 0.8).
  const Interval i = wilsonInterval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 1e-4);
  EXPECT_NEAR(i.high, 0.9433, 1e-4);
  // 0 and n successes: one bound at the edge, the other 1 - 0.7225 = 0.2775 away
  // (z² / (n + z²) for n = 10).
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 10).low, 0.0);
  EXPECT_NEAR(wilsonInterval(0, 10).high, 0.2775, 1e-4);
  EXPECT_NEAR(wilsonInterval(10, 10).low, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(wilsonInterval(10, 10).high, 1.0);
}

TEST(WilsonInterval, NarrowsWithMoreTrials) {
  const Interval small = wilsonInterval(5, 10), large = wilsonInterval(500, 1000);
  EXPECT_LT(large.high - large.low, (small.high - small.low) / 5);  // ~1/sqrt(100) as wide
  EXPECT_NEAR((small.low + small.high) / 2, 0.5, 1e-12);            // symmetric at p = 0.5
}

TEST(WilsonInterval, RejectsBadCounts) {
  EXPECT_THROW(wilsonInterval(0, 0), Error);
  EXPECT_THROW(wilsonInterval(-1, 5), Error);
  EXPECT_THROW(wilsonInterval(6, 5), Error);
  EXPECT_THROW(wilsonInterval(1, 5, 0.0), Error);
}

}  // namespace
}  // namespace tango::eval
