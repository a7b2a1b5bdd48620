#include "perception/classical/geometric_traversability.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "perception/classical_fixtures.hpp"

namespace tango::perception {
namespace {

Observation withRgb(const cv::Mat& depth) { return Observation{cv::Mat(depth.size(), CV_8UC3, cv::Scalar(0)), depth, {}}; }

TEST(GeometricTraversability, FlatFloorWithBox) {
  const CameraConfig camera;  // 320×240, 120° hfov, 0.4 m above the floor
  cv::Mat floor;
  const cv::Mat depth = test::floorDepth(camera, &floor);
  const auto trav = makeGeometricTraversability({}, camera);
  const cv::Mat mask = trav->traversable(withRgb(depth), {}, depth);
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_GT(test::iou(mask != 0, floor != 0), 0.95);
  // The box face is an obstacle, all but the pixels within tolerance_m of its foot.
  const cv::Mat box = (depth == 1.5f) & (floor == 0);
  EXPECT_LT(cv::countNonZero(box & (mask != 0)), 0.2 * cv::countNonZero(box));
}

TEST(GeometricTraversability, NoisyDepthLikeAPrediction) {
  // Depth error moves a point along its ray, so a relative error e changes its height above
  // the floor by e · 0.4 m: 5 % noise (a monocular prediction) stays inside the 5 cm band.
  const CameraConfig camera;
  cv::Mat floor;
  cv::Mat depth = test::floorDepth(camera, &floor);
  cv::Mat noise(depth.size(), CV_32FC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 1.0, 0.05);
  depth = depth.mul(cv::max(noise, 0.5));
  EXPECT_GT(test::iou(geometricTraversable(depth, {}, camera, {}) != 0, floor != 0), 0.9);
}

TEST(GeometricTraversability, PriorAloneAndRefinedAgree) {
  const CameraConfig camera;
  cv::Mat floor;
  const cv::Mat depth = test::floorDepth(camera, &floor);
  GeometricTraversabilityConfig prior_only;
  prior_only.refine_plane = false;
  const cv::Mat a = geometricTraversable(depth, {}, camera, prior_only);
  const cv::Mat b = geometricTraversable(depth, {}, camera, {});
  EXPECT_GT(test::iou(a != 0, floor != 0), 0.95);
  EXPECT_GT(test::iou(a != 0, b != 0), 0.98);
}

TEST(GeometricTraversability, RefinementRecoversAWrongHeight) {
  // The floor is 0.45 m below the camera but the config says 0.4 m: with a 3 cm tolerance
  // the prior finds no floor; RANSAC around it (shift limit 0.1 m) recovers the plane.
  CameraConfig rendered;
  rendered.height_m = 0.45;
  cv::Mat floor;
  const cv::Mat depth = test::floorDepth(rendered, &floor);
  const CameraConfig believed;
  GeometricTraversabilityConfig config;
  config.tolerance_m = 0.03;
  config.refine_plane = false;
  EXPECT_LT(test::iou(geometricTraversable(depth, {}, believed, config) != 0, floor != 0), 0.2);
  config.refine_plane = true;
  EXPECT_GT(test::iou(geometricTraversable(depth, {}, believed, config) != 0, floor != 0), 0.95);
  const auto plane = refineGroundPlane(depth, Intrinsics::fromConfig(believed), priorGroundPlane(0.4, 0.0), config);
  ASSERT_TRUE(plane.has_value());
  EXPECT_NEAR(plane->offset_m, 0.45, 0.005);
  EXPECT_NEAR(plane->normal.y(), 1.0, 1e-3);
}

TEST(GeometricTraversability, PitchedCamera) {
  // Depth of a floor seen by a camera pitched down 15°: the prior must use the pitch.
  CameraConfig camera;
  const Intrinsics k = Intrinsics::fromConfig(camera);
  const GroundPlane plane = priorGroundPlane(camera.height_m, 15.0);
  cv::Mat depth(camera.height, camera.width, CV_32FC1, cv::Scalar(0));
  for (int r = 0; r < camera.height; ++r)
    for (int c = 0; c < camera.width; ++c) {
      const double along = plane.normal.dot(Vec3d((c - k.cx) / k.fx, (r - k.cy) / k.fy, 1.0));
      if (along > 0 && plane.offset_m / along < camera.max_depth_m)
        depth.at<float>(r, c) = static_cast<float>(plane.offset_m / along);
    }
  const cv::Mat truth = depth > 0;
  GeometricTraversabilityConfig config;
  config.refine_plane = false;
  EXPECT_LT(test::iou(geometricTraversable(depth, {}, camera, config) != 0, truth), 0.5);  // level prior is wrong
  config.camera_pitch_deg = 15.0;
  EXPECT_GT(test::iou(geometricTraversable(depth, {}, camera, config) != 0, truth), 0.99);
}

TEST(GeometricTraversability, SegmentMajority) {
  const CameraConfig camera;
  cv::Mat floor;
  const cv::Mat depth = test::floorDepth(camera, &floor);
  // One segment = the bottom half of the image: mostly floor, so all of it is floor, box included.
  cv::Mat half(depth.size(), CV_8UC1, cv::Scalar(0));
  half.rowRange(120, 240).setTo(255);
  Segments segs;
  segs.width = camera.width;
  segs.height = camera.height;
  segs.items.push_back(segmentFromMask(half));
  const cv::Mat mask = geometricTraversable(depth, segs, camera, {});
  EXPECT_EQ(cv::countNonZero(mask.rowRange(120, 240)), 120 * 320);
  EXPECT_EQ(cv::countNonZero(mask.rowRange(0, 120)), cv::countNonZero(floor.rowRange(0, 120)));  // per pixel
  // A segment on the box face is not floor.
  const cv::Mat box = ((depth == 1.5f) & (floor == 0));
  segs.items.push_back(segmentFromMask(box));
  sortByAreaDescending(segs);
  const cv::Mat with_box = geometricTraversable(depth, segs, camera, {});
  EXPECT_EQ(cv::countNonZero(with_box & box), 0);
}

TEST(GeometricTraversability, MixedSegmentsKeepThePerPixelMask) {
  // One 4x4 segment, 6 of its 16 pixels floor (fraction 0.375): within 0.35 of the 0.5
  // majority it straddles the floor edge and keeps the per-pixel mask; with no band it is not floor.
  cv::Mat mask(4, 4, CV_8UC1, cv::Scalar(0));
  mask.rowRange(0, 1).setTo(1);
  mask(cv::Rect(0, 1, 2, 1)).setTo(1);
  const cv::Mat depth(4, 4, CV_32FC1, cv::Scalar(1.f));
  Segments segs;
  segs.width = segs.height = 4;
  segs.items.push_back(segmentFromMask(cv::Mat(4, 4, CV_8UC1, cv::Scalar(1))));
  EXPECT_EQ(cv::countNonZero(segmentMajority(mask, depth, segs, 0.5, 0.35)), 6);
  EXPECT_EQ(cv::countNonZero(segmentMajority(mask, depth, segs, 0.5, 0.0)), 0);
  EXPECT_EQ(cv::countNonZero(segmentMajority(mask, depth, segs, 0.5, 0.1)), 0);  // 0.375 is 0.125 from 0.5
}

TEST(GeometricTraversability, Deterministic) {
  CameraConfig camera;
  camera.height_m = 0.43;
  const cv::Mat depth = test::floorDepth(camera, nullptr);
  camera.height_m = 0.4;
  EXPECT_EQ(cv::countNonZero(geometricTraversable(depth, {}, camera, {}) != geometricTraversable(depth, {}, camera, {})),
            0);
}

TEST(GeometricTraversability, RejectsBadInput) {
  const CameraConfig camera;
  const auto trav = makeGeometricTraversability({}, camera);
  const cv::Mat depth = test::floorDepth(camera, nullptr);
  EXPECT_THROW(trav->traversable(Observation{}, {}, depth), Error);  // no rgb
  EXPECT_THROW(trav->traversable(withRgb(depth), {}, cv::Mat()), Error);
  cv::Mat wrong_type;
  depth.convertTo(wrong_type, CV_64FC1);
  EXPECT_THROW(geometricTraversable(wrong_type, {}, camera, {}), Error);
  const cv::Mat small(120, 160, CV_32FC1, cv::Scalar(1));
  EXPECT_THROW(trav->traversable(withRgb(depth), {}, small), Error);   // depth vs rgb
  EXPECT_THROW(geometricTraversable(small, {}, camera, {}), Error);   // depth vs camera
  cv::Mat nan = depth.clone();
  nan.at<float>(200, 100) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(trav->traversable(withRgb(nan), {}, nan), Error);
  cv::Mat negative = depth.clone();
  negative.at<float>(10, 10) = -1.f;
  EXPECT_THROW(geometricTraversable(negative, {}, camera, {}), Error);
  Segments other;
  other.width = 160;
  other.height = 120;
  other.items.push_back(segmentFromMask(cv::Mat(120, 160, CV_8UC1, cv::Scalar(1))));
  EXPECT_THROW(geometricTraversable(depth, other, camera, {}), Error);
  GeometricTraversabilityConfig bad;
  bad.tolerance_m = 0;
  EXPECT_THROW(makeGeometricTraversability(bad, camera), Error);
  bad = {};
  bad.camera_pitch_deg = std::nan("");
  EXPECT_THROW(makeGeometricTraversability(bad, camera), Error);
}

}  // namespace
}  // namespace tango::perception
