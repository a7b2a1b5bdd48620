#include "eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::eval {
namespace {

TEST(Metrics, PathLengthIgnoresHeight) {
  // A 3-4-5 triangle leg in xz plus a height change that is not travel.
  const std::vector<Vec3d> path{{0, 0, 0}, {3, 0.1, 0}, {3, 0.1, 4}};
  EXPECT_DOUBLE_EQ(pathLength(path), 7.0);
  EXPECT_DOUBLE_EQ(pathLength({}), 0.0);
  EXPECT_THROW(pathLength({{0, 0, 0}, {NAN, 0, 0}}), Error);
}

TEST(Metrics, SplIsShortestOverMaxOfShortestAndTravelled) {
  EXPECT_DOUBLE_EQ(spl(true, 4.0, 8.0), 0.5);   // detour twice as long
  EXPECT_DOUBLE_EQ(spl(true, 4.0, 3.0), 1.0);   // stopped 1 m early, inside the radius
  EXPECT_DOUBLE_EQ(spl(false, 4.0, 4.0), 0.0);  // failures score 0
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 0.0), 1.0);   // started at the goal
  EXPECT_THROW(spl(true, -1.0, 2.0), Error);
  EXPECT_THROW(spl(true, 1.0, INFINITY), Error);
}

TEST(Metrics, ProgressClampsAtZero) {
  EXPECT_DOUBLE_EQ(progress(false, 4.0, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(progress(false, 4.0, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(progress(true, 4.0, 9.0), 1.0);
}

TEST(Metrics, OutcomeNamesRoundTrip) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kExceededSteps, Outcome::kError})
    EXPECT_EQ(outcomeFromName(outcomeName(o)), o);
  EXPECT_THROW(outcomeFromName("won"), Error);
}

}  // namespace
}  // namespace tango::eval
