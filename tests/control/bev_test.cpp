#include "control/bev.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::control {
namespace {

// A single-pixel frame: depth d at (row, col), traversable or not.
struct OnePixel {
  cv::Mat depth, traversable;
  OnePixel(const Intrinsics& k, int row, int col, float d, bool trav)
      : depth(k.height, k.width, CV_32FC1, cv::Scalar(0)), traversable(k.height, k.width, CV_8UC1, cv::Scalar(0)) {
    depth.at<float>(row, col) = d;
    traversable.at<std::uint8_t>(row, col) = trav;
  }
};

// Pixel whose ray passes through camera point (x, y, z) for intrinsics k.
cv::Point pixelOf(const Intrinsics& k, double x, double y, double z) {
  const Vec2d uv = k.project({x, y, z});
  return {static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y()))};
}


TEST(BevConfig, DefaultsAreTheReferenceGrid) {
  const BevConfig c;
  EXPECT_EQ(c.cols(), 80);  // 10 m / 0.125 m (docs/reference.md §11.1)
  EXPECT_EQ(c.rows(), 80);
  EXPECT_NO_THROW(c.validate());
}

TEST(BevConfig, RejectsBadValues) {
  for (auto edit : {+[](BevConfig& c) { c.cell_size_m = -0.1; }, +[](BevConfig& c) { c.cell_size_m = NAN; },
                    +[](BevConfig& c) { c.blur_cells = 4; }, +[](BevConfig& c) { c.erosion_cells = 0; },
                    +[](BevConfig& c) { c.robot_height_m = 0; }, +[](BevConfig& c) { c.z_offset_cells = 80; }}) {
    BevConfig c;
    edit(c);
    EXPECT_THROW(c.validate(), Error);
  }
}

TEST(ProjectToBev, FloorPointLandsInItsCell) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  const BevRays rays = bevRays(k, false);
  // A floor point 2 m ahead, 1 m right: col floor(1/0.125)+40 = 48, row floor(2/0.125)-3 = 13.
  const cv::Point p = pixelOf(k, 1.0, 0.4, 2.0);
  OnePixel f(k, p.y, p.x, 2.0f, true);
  BevGrids g;
  projectToBev(f.depth, f.traversable, rays, BevConfig{}, false, g);
  EXPECT_EQ(cv::countNonZero(g.free), 1);
  EXPECT_EQ(g.free.at<std::uint8_t>(13, 48), 1);
  EXPECT_EQ(cv::countNonZero(g.occupied), 0);
  EXPECT_EQ(g.points_used, 1);
}

TEST(ProjectToBev, ObstacleOverridesFreeInTheSameCell) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  const BevRays rays = bevRays(k, false);
  cv::Mat depth(k.height, k.width, CV_32FC1, cv::Scalar(0)), trav(k.height, k.width, CV_8UC1, cv::Scalar(0));
  const cv::Point a = pixelOf(k, 0.3, 0.4, 3.0), b = pixelOf(k, 0.3, 0.3, 3.0);  // same column, floor and 10 cm up
  depth.at<float>(a.y, a.x) = 3.0f;
  trav.at<std::uint8_t>(a.y, a.x) = 1;
  depth.at<float>(b.y, b.x) = 3.0f;
  BevGrids g;
  projectToBev(depth, trav, rays, BevConfig{}, false, g);
  EXPECT_EQ(cv::countNonZero(g.free), 0);  // free iff no non-traversable point (docs/reference.md §11.2 step 5)
  EXPECT_EQ(cv::countNonZero(g.occupied), 1);
}

TEST(ProjectToBev, PointsAboveTheCameraAreObstaclesOnlyInFixedMode) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  // A table top 0.75 m above the floor (0.35 m above the camera), 2 m ahead.
  const cv::Point p = pixelOf(k, 0.0, -0.35, 2.0);
  OnePixel f(k, p.y, p.x, 2.0f, false);
  BevGrids fixed, ref;
  projectToBev(f.depth, f.traversable, bevRays(k, false), BevConfig{}, false, fixed);
  projectToBev(f.depth, f.traversable, bevRays(k, true), BevConfig{}, true, ref);
  EXPECT_EQ(cv::countNonZero(fixed.occupied), 1);
  EXPECT_EQ(cv::countNonZero(ref.occupied), 0);  // reference keeps Y > 0 only (docs/reference.md §11.1 (a))
  // Above robot_height_m (1.5 m above the floor) it is ignored in fixed mode too.
  const cv::Point q = pixelOf(k, 0.0, -1.3, 2.0);
  OnePixel high(k, q.y, q.x, 2.0f, false);
  projectToBev(high.depth, high.traversable, bevRays(k, false), BevConfig{}, false, fixed);
  EXPECT_EQ(cv::countNonZero(fixed.occupied), 0);
}

TEST(ProjectToBev, NearPointsWrapInReferenceModeAndClampOtherwise) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  // Z = 0.2 m: floor(0.2 / 0.125) - 3 = -2 → the reference's row 78 (docs/reference.md §11.1 (b)).
  const cv::Point p = pixelOf(k, 0.0, 0.1, 0.2);
  OnePixel f(k, p.y, p.x, 0.2f, false);
  BevGrids fixed, ref;
  projectToBev(f.depth, f.traversable, bevRays(k, false), BevConfig{}, false, fixed);
  projectToBev(f.depth, f.traversable, bevRays(k, true), BevConfig{}, true, ref);
  EXPECT_EQ(ref.occupied.at<std::uint8_t>(78, 40), 1);
  EXPECT_EQ(fixed.occupied.at<std::uint8_t>(0, 40), 1);
  EXPECT_EQ(cv::countNonZero(fixed.occupied.rowRange(70, 80)), 0);
}

TEST(ProjectToBev, NegativeXUsesFloor) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  // X = -0.05: floor(-0.4) = -1 → col 39, not 40.
  const double z = 2.0;
  const cv::Point p = pixelOf(k, -0.05, 0.4, z);
  const Vec3d back = k.unproject(p.x, p.y, z);
  ASSERT_LT(back.x(), 0.0);
  ASSERT_GT(back.x(), -0.125);
  OnePixel f(k, p.y, p.x, static_cast<float>(z), true);
  BevGrids g;
  projectToBev(f.depth, f.traversable, bevRays(k, false), BevConfig{}, false, g);
  EXPECT_EQ(g.free.at<std::uint8_t>(13, 39), 1);
}

TEST(ProjectToBev, RejectsBadDepthWithThePixel) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  const BevRays rays = bevRays(k, false);
  BevGrids g;
  for (float bad : {NAN, INFINITY, -1.0f}) {
    OnePixel f(k, 7, 9, bad, true);
    try {
      projectToBev(f.depth, f.traversable, rays, BevConfig{}, false, g);
      ADD_FAILURE() << "no error for depth " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("(row 7, col 9)"), std::string::npos) << e.what();
    }
  }
}

TEST(ProjectToBev, RejectsWrongTypesAndSizes) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  const BevRays rays = bevRays(k, false);
  BevGrids g;
  const cv::Mat depth(k.height, k.width, CV_32FC1, cv::Scalar(1)), trav(k.height, k.width, CV_8UC1, cv::Scalar(1));
  EXPECT_THROW(projectToBev(cv::Mat(), trav, rays, BevConfig{}, false, g), Error);
  EXPECT_THROW(projectToBev(depth, cv::Mat(), rays, BevConfig{}, false, g), Error);
  EXPECT_THROW(projectToBev(cv::Mat(k.height, k.width, CV_64FC1), trav, rays, BevConfig{}, false, g), Error);
  EXPECT_THROW(projectToBev(depth, cv::Mat(k.height, k.width, CV_32FC1), rays, BevConfig{}, false, g), Error);
  EXPECT_THROW(projectToBev(depth, cv::Mat(k.height - 1, k.width, CV_8UC1), rays, BevConfig{}, false, g), Error);
  const cv::Mat small(120, 160, CV_32FC1, cv::Scalar(1)), small_t(120, 160, CV_8UC1, cv::Scalar(1));
  EXPECT_THROW(projectToBev(small, small_t, rays, BevConfig{}, false, g), Error);  // intrinsics are 320x240
}

}  // namespace
}  // namespace tango::control
