#include "control/path_smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::control {
namespace {

std::vector<BevCell> column(int col, int rows) {
  std::vector<BevCell> cells;
  for (int r = 0; r < rows; ++r) cells.push_back({r, col});
  return cells;
}

TEST(NotAKnotSpline, ReproducesACubicExactly) {
  // A not-a-knot spline interpolating samples of a cubic is that cubic.
  auto f = [](double t) { return 0.5 - 2.0 * t + 0.7 * t * t - 0.3 * t * t * t; };
  for (int m : {4, 5, 9}) {
    std::vector<double> t, y;
    for (int i = 0; i < m; ++i) {
      t.push_back(i * 0.7 + 0.1 * i * i);  // uneven spacing
      y.push_back(f(t.back()));
    }
    std::vector<double> at, out;
    for (int i = 0; i < 25; ++i) at.push_back(t.back() * i / 24.0);
    notAKnotSpline(t, y, at, out);
    for (std::size_t i = 0; i < at.size(); ++i) EXPECT_NEAR(out[i], f(at[i]), 1e-9) << "m=" << m << " t=" << at[i];
  }
}

TEST(NotAKnotSpline, InterpolatesItsKnots) {
  const std::vector<double> t = {0, 1, 2.5, 3, 4.2, 6}, y = {0, 2, -1, 0.5, 3, 1};
  std::vector<double> out;
  notAKnotSpline(t, y, t, out);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(out[i], y[i], 1e-12);
}

TEST(NotAKnotSpline, RejectsTooFewOrUnsortedKnots) {
  std::vector<double> out;
  EXPECT_THROW(notAKnotSpline({0, 1, 2}, {0, 1, 2}, {0.5}, out), Error);
  EXPECT_THROW(notAKnotSpline({0, 1, 1, 2}, {0, 1, 2, 3}, {0.5}, out), Error);
}

TEST(SmoothPath, StraightPathHasZeroHeadings) {
  SmoothedPath s;
  for (bool compat : {false, true}) {
    smoothPath(column(40, 30), BevConfig{}, 5, 20, compat, s);
    ASSERT_EQ(s.poses.size(), 20u);
    EXPECT_TRUE(s.spline_used);
    for (const PathPose& p : s.poses) EXPECT_NEAR(p.heading_rad, 0.0, 1e-12);
    EXPECT_NEAR(s.poses.front().x_m, compat ? 0.0 : 0.0625, 1e-12);  // col 40: x = 0 (ref) or its centre
  }
}

TEST(SmoothPath, ReferenceSkipsTheSplineBelowFourPoints) {
  // 10 cells → every 5th → 2 points: raw, headings of the raw steps (docs/reference.md §11.6 step 4).
  std::vector<BevCell> cells;
  for (int r = 0; r < 10; ++r) cells.push_back({r, 40 + r / 2});
  SmoothedPath s;
  smoothPath(cells, BevConfig{}, 5, 20, true, s);
  EXPECT_FALSE(s.spline_used);
  ASSERT_EQ(s.poses.size(), 2u);
  EXPECT_EQ(s.kept_points, 2);
  // (row 0, col 40) → (row 5, col 42): atan2(2 * 0.125, 5 * 0.125), float32 in the reference.
  EXPECT_NEAR(s.poses[1].heading_rad, std::atan2(2.0, 5.0), 1e-6);
  // Fixed mode keeps the goal cell and samples the parabola through the 3 points.
  smoothPath(cells, BevConfig{}, 5, 20, false, s);
  EXPECT_TRUE(s.spline_used);
  EXPECT_EQ(s.kept_points, 3);
  EXPECT_EQ(s.poses.size(), 20u);
  EXPECT_GT(s.poses[1].heading_rad, 0.0);
}

TEST(SmoothPath, BendingRightGivesPositiveHeadings) {
  std::vector<BevCell> cells;
  for (int r = 0; r < 30; ++r) cells.push_back({r, 40 + r});  // 45° to the right
  SmoothedPath s;
  smoothPath(cells, BevConfig{}, 5, 20, false, s);
  EXPECT_NEAR(s.poses[1].heading_rad, M_PI / 4, 1e-9);
  EXPECT_EQ(s.poses[0].heading_rad, 0.0);  // the robot's own heading
}

TEST(SmoothPath, RejectsTooShortPaths) {
  SmoothedPath s;
  EXPECT_THROW(smoothPath({{0, 40}}, BevConfig{}, 5, 20, false, s), Error);
}

}  // namespace
}  // namespace tango::control
