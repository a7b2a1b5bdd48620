#include "topomap/gt_metric.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

// A 64×48 view from a camera 1 m above the origin facing -z: a wall (instance 2) 4 m
// ahead in the upper half, the floor (1) below, a box (3) 2.5 m ahead in the middle,
// a 4-pixel speck (4), and unlabelled pixels (0). The navigable floor is the room
// x ∈ [-3, 3], z ∈ [-8, 0.5] at y = 0, convex, so geodesics are straight lines.
struct Scene {
  GtMetricView view;
  Vec3d goal{2.0, 0.0, -6.0};
  SnapFn snap = [](const Vec3d& p) -> std::optional<Vec3d> {
    return Vec3d(std::clamp(p.x(), -3.0, 3.0), 0.0, std::clamp(p.z(), -8.0, 0.5));
  };
  GeodesicToGoalFn geodesic;
  Scene() {
    geodesic = [this](const Vec3d& p) { return (p - goal).norm(); };
    CameraConfig cam;
    cam.width = 64, cam.height = 48, cam.hfov_deg = 90;
    view.intrinsics = Intrinsics::fromConfig(cam);
    view.world_from_camera = worldFromCamera(Pose{}, 1.0);
    view.agent_position = Vec3d::Zero();
    view.instances = cv::Mat(48, 64, CV_32SC1, cv::Scalar(2));
    view.depth = cv::Mat(48, 64, CV_32FC1, cv::Scalar(4.f));
    const auto& K = view.intrinsics;
    for (int r = 0; r < 48; ++r) {
      if (r <= K.cy + 1) continue;
      const float z = static_cast<float>(1.0 * K.fy / (r - K.cy));  // floor plane 1 m below the camera
      if (z > 4.f) continue;  // the wall occludes the floor beyond it
      view.instances.row(r).setTo(1);
      view.depth.row(r).setTo(z);
    }
    view.instances(cv::Rect(28, 18, 10, 14)).setTo(3);
    view.depth(cv::Rect(28, 18, 10, 14)).setTo(2.5f);
    view.instances(cv::Rect(2, 2, 4, 1)).setTo(4);
    view.instances(cv::Rect(50, 2, 10, 10)).setTo(0);
  }
};

// Independent brute force: the minimum geodesic over every pixel of the instance that
// passes the closer test (what the sampled estimate converges to).
float bruteForce(const Scene& s, std::int32_t id) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < s.view.instances.rows; ++r)
    for (int c = 0; c < s.view.instances.cols; ++c) {
      if (s.view.instances.at<std::int32_t>(r, c) != id) continue;
      const double d = s.view.depth.at<float>(r, c);
      const Vec3d cam((c - s.view.intrinsics.cx) * d / s.view.intrinsics.fx,
                      (r - s.view.intrinsics.cy) * d / s.view.intrinsics.fy, d);
      const Vec3d p = s.view.world_from_camera * cam;
      const Vec3d q = *s.snap(p);
      if (q.norm() < p.norm() + 1e-3) best = std::min(best, (q - s.goal).norm());
    }
  return std::isfinite(best) ? static_cast<float>(best) : kUnknownCost;
}

TEST(GtMetric, EqualsBruteForceGeodesicsWhenEveryPixelIsSampled) {
  const Scene s;
  GtMetricConfig config;
  config.samples_per_instance = 64 * 48;  // >= every instance's area: all pixels sampled
  const auto costs = gtMetricInstanceCosts(s.view, s.snap, s.geodesic, config);
  ASSERT_EQ(costs.size(), 5u);  // ids 0..4, ascending
  for (const auto& ic : costs) {
    if (ic.id == 0 || ic.id == 4) {
      EXPECT_EQ(ic.cost, kUnknownCost) << ic.id;  // "none" and a speck of <= 4 px (ceil(0.001·3072))
      continue;
    }
    EXPECT_NEAR(ic.cost, bruteForce(s, static_cast<std::int32_t>(ic.id)), 1e-5) << ic.id;
    EXPECT_LT(ic.cost, kUnknownCost);
  }
}

TEST(GtMetric, TwentySamplesBoundTheBruteForceFromAbove) {
  const Scene s;
  const auto costs = gtMetricInstanceCosts(s.view, s.snap, s.geodesic);
  for (const auto& ic : costs) {
    if (ic.id == 0 || ic.id == 4) continue;
    EXPECT_GE(ic.cost, bruteForce(s, static_cast<std::int32_t>(ic.id)) - 1e-5);
    EXPECT_LE(ic.kept_samples, 20);
    EXPECT_GT(ic.kept_samples, 0);
  }
  // The wall (z = -4) is nearest the goal (2, -6) straight in front of it at x = 2,
  // 2 m away; one of the 20 samples lands about 6 cm beside that point.
  EXPECT_NEAR(costs[2].cost, 2.0, 0.01);
}

TEST(GtMetric, GoalMaskPaintsEveryPixelWithItsInstanceCost) {
  const Scene s;
  const GoalMask m = gtMetricGoalMask(s.view, s.snap, s.geodesic);
  const auto costs = gtMetricInstanceCosts(s.view, s.snap, s.geodesic);
  ASSERT_EQ(m.costs.type(), CV_32FC1);
  for (int r = 0; r < 48; ++r)
    for (int c = 0; c < 64; ++c) {
      const int id = s.view.instances.at<std::int32_t>(r, c);
      ASSERT_EQ(m.costs.at<float>(r, c), costs[id].cost) << r << "," << c;
    }
  ASSERT_EQ(m.segments.size(), 4u);  // instances 1..4 (0 is not a region)
  EXPECT_EQ(m.segments[2].instance_id, 3u);
  EXPECT_EQ(m.segments[2].centroid, Vec2f(32, 24));  // box pixels 28..37 × 18..31, truncated mean
}

TEST(GtMetric, SamplesFartherAfterSnappingOrWithoutDepthAreDropped) {
  Scene s;
  s.view.depth(cv::Rect(28, 18, 10, 14)).setTo(0.f);  // the box has no depth
  auto costs = gtMetricInstanceCosts(s.view, s.snap, s.geodesic);
  EXPECT_EQ(costs[3].cost, kUnknownCost);
  EXPECT_EQ(costs[3].kept_samples, 0);
  // A snap that throws everything 100 m away fails the closer test everywhere.
  const SnapFn far = [](const Vec3d& p) -> std::optional<Vec3d> { return p + Vec3d(100, 0, 0); };
  costs = gtMetricInstanceCosts(s.view, far, s.geodesic);
  for (const auto& ic : costs) EXPECT_EQ(ic.cost, kUnknownCost);
  // Unreachable goal: +inf geodesics → 99.
  costs = gtMetricInstanceCosts(s.view, s.snap, [](const Vec3d&) { return std::numeric_limits<double>::infinity(); });
  for (const auto& ic : costs) EXPECT_EQ(ic.cost, kUnknownCost);
}

TEST(GtMetric, RejectsBadInput) {
  Scene s;
  GtMetricView v = s.view;
  v.depth = cv::Mat(10, 10, CV_32FC1);
  EXPECT_THROW(gtMetricInstanceCosts(v, s.snap, s.geodesic), Error);
  v = s.view;
  v.instances.convertTo(v.instances, CV_16UC1);
  EXPECT_THROW(gtMetricInstanceCosts(v, s.snap, s.geodesic), Error);
  v = s.view;
  v.intrinsics.width = 320;
  EXPECT_THROW(gtMetricInstanceCosts(v, s.snap, s.geodesic), Error);
  EXPECT_THROW(gtMetricInstanceCosts(s.view, SnapFn{}, s.geodesic), Error);
  GtMetricConfig bad;
  bad.samples_per_instance = 0;
  EXPECT_THROW(gtMetricInstanceCosts(s.view, s.snap, s.geodesic, bad), Error);
}

}  // namespace
}  // namespace tango::topomap
