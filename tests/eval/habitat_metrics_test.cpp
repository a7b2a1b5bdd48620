#include "eval/habitat_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tango::eval {
namespace {

// On an open flat floor the geodesic distance is the straight line.
DistanceToGoal straightLineTo(const Vec3d& goal) {
  return [goal](const Vec3d& p) { return (p - goal).norm(); };
}

TEST(HabitatMetrics, SoftSplMatchesAHandComputedFailedRun) {
  // Goal 5 m ahead along x; the robot goes 3 m sideways, then 4 m along x and runs out of
  // steps at (4, 0, 3): d0 = 5, L = 3 + 4 = 7, final = sqrt(1 + 9).
  // soft_spl = (1 - sqrt(10) / 5) · 5 / 7 = (5 - sqrt(10)) / 7 = 0.2625317...
  const std::vector<Vec3d> path{{0, 0, 0}, {0, 0, 3}, {4, 0, 3}};
  const HabitatMetrics m = habitatMetrics(path, straightLineTo({5, 0, 0}), 1.0);
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.num_steps, 2);
  EXPECT_DOUBLE_EQ(m.start_distance, 5.0);
  EXPECT_DOUBLE_EQ(m.path_length, 7.0);
  EXPECT_DOUBLE_EQ(m.distance_to_goal, std::sqrt(10.0));
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_NEAR(m.soft_spl, 0.2625317634, 1e-9);
}

TEST(HabitatMetrics, SoftSplMatchesAHandComputedSuccessfulRun) {
  // Same start and goal; the detour continues to (5, 0, 3) and down to 0.6 m from the
  // goal: L = 3 + 5 + 2.4 = 10.4, inside the 1 m radius.
  // spl = 5 / 10.4 = 0.4807692...; soft_spl = (1 - 0.6 / 5) · 5 / 10.4 = 4.4 / 10.4.
  const std::vector<Vec3d> path{{0, 0, 0}, {0, 0, 3}, {5, 0, 3}, {5, 0, 0.6}};
  const HabitatMetrics m = habitatMetrics(path, straightLineTo({5, 0, 0}), 1.0);
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.num_steps, 3);
  EXPECT_NEAR(m.distance_to_goal, 0.6, 1e-12);
  EXPECT_NEAR(m.spl, 5.0 / 10.4, 1e-12);
  EXPECT_NEAR(m.soft_spl, 4.4 / 10.4, 1e-12);
  EXPECT_LT(m.soft_spl, m.spl);  // a success short of the goal is not full soft success
}

TEST(HabitatMetrics, SoftSplEdgeCases) {
  EXPECT_DOUBLE_EQ(softSpl(4.0, 0.0, 4.0), 1.0);   // straight to the goal
  EXPECT_DOUBLE_EQ(softSpl(4.0, 6.0, 2.0), 0.0);   // ended further away than it started
  EXPECT_DOUBLE_EQ(softSpl(0.0, 0.0, 0.0), 1.0);   // started at the goal
  EXPECT_DOUBLE_EQ(softSpl(4.0, std::numeric_limits<double>::infinity(), 3.0), 0.0);  // fell off the navmesh
  EXPECT_DOUBLE_EQ(softSpl(4.0, 1.0, 2.0), 0.75);  // shorter than d0: no path penalty
}

TEST(HabitatMetrics, RejectsBadInput) {
  EXPECT_THROW(softSpl(-1.0, 1.0, 1.0), Error);
  EXPECT_THROW(softSpl(NAN, 1.0, 1.0), Error);
  EXPECT_THROW(softSpl(1.0, NAN, 1.0), Error);
  EXPECT_THROW(softSpl(1.0, 1.0, INFINITY), Error);
  EXPECT_THROW(habitatMetrics({}, straightLineTo({1, 0, 0}), 1.0), Error);
  EXPECT_THROW(habitatMetrics({{0, 0, 0}}, straightLineTo({1, 0, 0}), 0.0), Error);
  EXPECT_THROW(habitatMetrics({{0, 0, 0}, {NAN, 0, 0}}, straightLineTo({1, 0, 0}), 1.0), Error);
  const DistanceToGoal unreachable = [](const Vec3d&) { return std::numeric_limits<double>::infinity(); };
  EXPECT_THROW(habitatMetrics({{0, 0, 0}}, unreachable, 1.0), Error);
}

}  // namespace
}  // namespace tango::eval
