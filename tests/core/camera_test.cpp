#include "core/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango {
namespace {

TEST(Intrinsics, SquarePixelsByDefault) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  // (320/2) / tan(60°) = 92.376
  EXPECT_NEAR(k.fx, 92.3760, 1e-4);
  EXPECT_DOUBLE_EQ(k.fy, k.fx);
  EXPECT_DOUBLE_EQ(k.cx, 159.5);
  EXPECT_DOUBLE_EQ(k.cy, 119.5);
}

TEST(Intrinsics, ReferenceQuirkReproducesSpecValues) {
  CameraConfig c;
  c.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(c);
  EXPECT_NEAR(k.fy, 69.282, 1e-3);  // docs/reference.md §0: (240/2) / tan(60°)
  EXPECT_DOUBLE_EQ(k.cx, 160.0);
  EXPECT_DOUBLE_EQ(k.cy, 120.0);
}

TEST(Intrinsics, ProjectInvertsUnproject) {
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  const Vec3d p = k.unproject(37.0, 201.0, 3.5);
  const Vec2d uv = k.project(p);
  EXPECT_NEAR(uv.x(), 37.0, 1e-9);
  EXPECT_NEAR(uv.y(), 201.0, 1e-9);
}

TEST(CameraConfig, RejectsImpossibleValues) {
  for (auto edit : {+[](CameraConfig& c) { c.hfov_deg = 0; }, +[](CameraConfig& c) { c.hfov_deg = NAN; },
                    +[](CameraConfig& c) { c.width = 0; }, +[](CameraConfig& c) { c.height = -3; },
                    +[](CameraConfig& c) { c.height_m = -1; }, +[](CameraConfig& c) { c.max_depth_m = 0; }}) {
    CameraConfig c;
    edit(c);
    EXPECT_THROW(c.validate(), Error);
  }
}

TEST(Geometry, CameraLooksAlongHeading) {
  Pose pose;
  pose.position = {1.0, 0.0, 2.0};
  pose.yaw_rad = 0.5;
  const Eigen::Isometry3d w = worldFromCamera(pose, 0.4);
  const Vec3d ahead = w * Vec3d(0, 0, 2.0);  // 2 m along the optical axis
  const Vec3d expected = pose.position + Vec3d(0, 0.4, 0) + 2.0 * pose.forward();
  EXPECT_TRUE(ahead.isApprox(expected, 1e-12)) << ahead.transpose();
  const Vec3d below = w * Vec3d(0, 1.0, 0);  // camera +y is down
  EXPECT_NEAR(below.y(), -0.6, 1e-12);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI / 2 - 4 * M_PI), -M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace tango
