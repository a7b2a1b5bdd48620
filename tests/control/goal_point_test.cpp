#include "control/goal_point.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tango::control {
namespace {

struct Images {
  cv::Mat depth, goal;
  explicit Images(const Intrinsics& k)
      : depth(k.height, k.width, CV_32FC1, cv::Scalar(1.0f)), goal(k.height, k.width, CV_32FC1, cv::Scalar(100.0f)) {}
};

TEST(ComputeGoalPoint, FarthestPixelOfTheLeastCostRegion) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  Images im(k);
  im.goal(cv::Rect(200, 100, 10, 10)).setTo(3.0f);  // region A, cost 3
  im.goal(cv::Rect(50, 100, 10, 10)).setTo(1.0f);   // region B, cost 1 (least)
  im.depth(cv::Rect(50, 100, 10, 10)).setTo(2.0f);
  im.depth.at<float>(105, 57) = 4.0f;  // its farthest pixel
  im.depth.at<float>(50, 250) = 9.0f;  // farther, but not in the goal
  const GoalPoint g = computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99.0);
  EXPECT_TRUE(g.goal_known);
  EXPECT_TRUE(g.has_depth);
  EXPECT_EQ(g.min_cost, 1.0f);
  EXPECT_EQ(g.pixel_row, 105);
  EXPECT_EQ(g.pixel_col, 57);
  EXPECT_EQ(g.tied_pixels, 1);
  const Vec3d p = k.unproject(57, 105, 4.0);
  EXPECT_NEAR(g.camera_point.x(), p.x(), 1e-12);
  EXPECT_EQ(g.cell.col, static_cast<int>(std::floor(p.x() / 0.125)) + 40);
  EXPECT_EQ(g.cell.row, static_cast<int>(std::floor(4.0 / 0.125)) - 3);
}

TEST(ComputeGoalPoint, ReferenceTruncatesNegativeX) {
  CameraConfig cam;
  cam.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(cam);
  Images im(k);
  // X = 4 * (150 - 160) / 92.376 = -0.433: trunc(-3.46) = -3 → col 37; floor → col 36.
  im.goal.at<float>(120, 150) = 0.0f;
  im.depth.at<float>(120, 150) = 4.0f;
  EXPECT_EQ(computeGoalPoint(im.depth, im.goal, k, BevConfig{}, true, 99.0).cell.col, 37);
  EXPECT_EQ(computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99.0).cell.col, 36);
}

TEST(ComputeGoalPoint, ReferenceMixesIndicesOfTiedPixels) {
  CameraConfig cam;
  cam.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(cam);
  Images im(k);
  im.goal.at<float>(100, 30) = 0.0f;  // two goal pixels at the same depth
  im.goal.at<float>(140, 300) = 0.0f;
  im.depth.at<float>(100, 30) = 5.0f;
  im.depth.at<float>(140, 300) = 5.0f;
  im.depth.at<float>(100, 140) = 6.0f;  // depth[r1, r2]: what the reference reads
  const GoalPoint ref = computeGoalPoint(im.depth, im.goal, k, BevConfig{}, true, 99.0);
  EXPECT_EQ(ref.tied_pixels, 2);
  EXPECT_EQ(ref.pixel_row, 100);
  EXPECT_EQ(ref.pixel_col, 140);  // r2 used as the column (docs/reference.md §11.4)
  EXPECT_FLOAT_EQ(ref.depth_m, 6.0f);
  const GoalPoint fixed = computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99.0);
  EXPECT_EQ(fixed.pixel_col, 30);  // first pixel in row-major order
  EXPECT_FLOAT_EQ(fixed.depth_m, 5.0f);
}

TEST(ComputeGoalPoint, UnknownGoalAndNoDepthAreReported) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  Images im(k);
  im.depth.setTo(0.0f);
  const GoalPoint g = computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99.0);
  EXPECT_FALSE(g.goal_known);
  EXPECT_FALSE(g.has_depth);
}

TEST(ComputeGoalPoint, FarGoalIsClippedIntoTheGrid) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  Images im(k);
  im.goal.at<float>(120, 0) = 0.0f;
  im.depth.at<float>(120, 0) = 50.0f;
  const GoalPoint g = computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99.0);
  EXPECT_EQ(g.cell.col, 0);
  EXPECT_EQ(g.cell.row, 79);
}

TEST(ComputeGoalPoint, RejectsBadInput) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  Images im(k);
  EXPECT_THROW(computeGoalPoint(im.depth, cv::Mat(), k, BevConfig{}, false, 99), Error);
  EXPECT_THROW(computeGoalPoint(im.depth, cv::Mat(k.height, k.width, CV_8UC1), k, BevConfig{}, false, 99), Error);
  EXPECT_THROW(computeGoalPoint(im.depth, im.goal(cv::Rect(0, 0, 10, 10)).clone(), k, BevConfig{}, false, 99), Error);
  im.goal.at<float>(3, 4) = NAN;
  EXPECT_THROW(computeGoalPoint(im.depth, im.goal, k, BevConfig{}, false, 99), Error);
}

}  // namespace
}  // namespace tango::control
