// The Navigator on a generated teach run (no simulator): every goal source and controller
// through one step(), frames as robots give them, and the map side held once.
#include "nav/navigator.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "nav_fixtures.hpp"

namespace tango::nav {
namespace {

const test::NavFixture& fixture() {
  static const test::NavFixture f = test::makeNavFixture();
  return f;
}

NavFrame frameAt(int offset_px, bool with_instances = true) {
  const Observation obs = topomap::renderSyntheticView(fixture().run, offset_px);
  NavFrame f;
  f.image = obs.rgb;
  f.depth = obs.depth;
  if (with_instances) f.instances = obs.instances;  // the gt back-ends read them
  return f;
}

Navigator topologicalNavigator(NavigatorConfig config = test::gtTopologicalConfig(fixture())) {
  const auto& f = fixture();
  return Navigator(config, f.map, NavGoal::instance(f.run.goal_instance_id), NavContext{&f.categories}, 0);
}

// Straight-line distances on the floor plane y = 0: the simulator's geodesics in an empty room.
class OpenFloor final : public GeodesicOracle {
 public:
  explicit OpenFloor(Vec3d goal) : goal_(std::move(goal)) {}
  std::optional<Vec3d> snap(const Vec3d& p) override { return Vec3d(p.x(), 0.0, p.z()); }
  double geodesicToGoal(const Vec3d& p) override { return (p - goal_).norm(); }

 private:
  Vec3d goal_;
};

TEST(Navigator, LocalisesAlongTheTeachRunAndArrivesAtTheGoal) {
  const auto& f = fixture();
  NavigatorConfig config = test::gtTopologicalConfig(f);
  config.topological.planner.use_goal_nbrs = false;  // path length 0 = the goal object alone
  Navigator nav = topologicalNavigator(config);
  const int images = f.map->map().imageCount(), step_px = f.run.config.step_px;
  constexpr int kStepsPerImage = 4;  // 0.05 m per step against ~0.2 m between teach images
  std::optional<int> first_path, last_path;
  int previous_image = 0;
  NavStep s;
  for (int j = 0; j <= (images - 1) * kStepsPerImage; ++j) {
    s = nav.step(frameAt(j * step_px / kStepsPerImage));
    EXPECT_NE(s.localization, LocalizationStatus::kLost) << "step " << j;
    ASSERT_TRUE(s.image.has_value());
    EXPECT_GE(*s.image, previous_image) << "step " << j;  // the estimate follows the run
    previous_image = *s.image;
    EXPECT_EQ(s.goal.costs.size(), s.depth.size());
    EXPECT_FALSE(s.segments.empty());  // the topological source segments every frame
    if (!first_path) first_path = s.path_length;
    last_path = s.path_length;
    if (j < images * kStepsPerImage / 2) {
      EXPECT_FALSE(s.arrived) << "step " << j;  // the goal image is not in the window yet
    }
  }
  ASSERT_TRUE(first_path && last_path);
  EXPECT_GT(*first_path, *last_path);
  EXPECT_EQ(*last_path, 0);  // the goal object itself is in view at the end
  EXPECT_GE(*s.image, images - 2);  // the history's mode trails the view by up to one image
  EXPECT_TRUE(s.arrived);
  ASSERT_TRUE(s.goal_distance_m.has_value());
  float goal_depth = 0;
  for (const auto& o : f.run.objects)
    if (o.id == f.run.goal_instance_id) goal_depth = o.depth_m;
  EXPECT_FLOAT_EQ(static_cast<float>(*s.goal_distance_m), goal_depth);  // the object's planar depth
}

TEST(Navigator, MapFeaturesAreExtractedOnceForEveryGoalAndEpisode) {
  const auto& f = fixture();
  Navigator nav = topologicalNavigator();
  const perception::FrameFeatures* first = f.map->features().front().get();
  nav.step(frameAt(0));
  nav.setGoal(NavGoal::mapNode(f.map->map().graph.firstNode(5)), 0);
  EXPECT_EQ(nav.resolvedGoal()->image, 5);
  const NavStep s = nav.step(frameAt(0));
  ASSERT_TRUE(s.path_length.has_value());
  nav.reset(std::nullopt);  // start image unknown: the first step searches the whole map
  nav.step(frameAt(3 * f.run.config.step_px));
  EXPECT_EQ(f.map->features().front().get(), first);  // the same features, never extracted again
  Navigator other = topologicalNavigator();           // another Navigator on the same NavMap shares them too
  other.step(frameAt(0));
  EXPECT_EQ(f.map->features().front().get(), first);
}

TEST(Navigator, VelocityFromMeasuredStepTimes) {
  Navigator nav = topologicalNavigator();
  NavFrame frame = frameAt(0);
  const double dt0 = nav.config().tango.time_delta_s;
  for (const auto& [t, dt] : {std::pair{10.0, dt0}, {10.2, 0.2}, {10.5, 0.3}}) {
    frame.timestamp_s = t;
    const NavStep s = nav.step(frame);
    EXPECT_NEAR(s.dt_s, dt, 1e-9) << t;
    if (!s.velocity.limited) {
      EXPECT_NEAR(s.velocity.linear_m_s, s.displacement.v_m / dt, 1e-9);
      EXPECT_NEAR(s.velocity.angular_rad_s, -s.displacement.yaw_rad / dt, 1e-9);
    }
    EXPECT_LE(std::abs(s.velocity.linear_m_s), nav.config().velocity.max_linear_m_s + 1e-12);
    EXPECT_LE(std::abs(s.velocity.angular_rad_s), nav.config().velocity.max_angular_rad_s + 1e-12);
  }
  frame.timestamp_s = 10.5;  // not after the previous frame
  EXPECT_THROW(nav.step(frame), Error);
  frame.timestamp_s = 10.6;  // still usable
  EXPECT_NEAR(nav.step(frame).dt_s, 0.1, 1e-9);
}

TEST(Navigator, DepthEncodingsAndHolesGiveTheSameStep) {
  NavFrame metres = frameAt(48);
  metres.depth.rowRange(0, 30).setTo(0.f);  // a band without readings
  NavFrame with_nan = metres;
  with_nan.depth = metres.depth.clone();
  with_nan.depth.rowRange(0, 30).setTo(std::numeric_limits<float>::quiet_NaN());
  with_nan.depth.at<float>(0, 0) = -std::numeric_limits<float>::infinity();
  NavFrame doubles = with_nan;
  with_nan.depth.convertTo(doubles.depth, CV_64F);
  std::vector<NavStep> steps;
  for (const NavFrame* f : {&metres, &with_nan, &doubles}) {
    Navigator nav = topologicalNavigator();
    steps.push_back(nav.step(*f));
  }
  for (const NavStep& s : steps) {
    EXPECT_EQ(s.displacement.v_m, steps[0].displacement.v_m);
    EXPECT_EQ(s.displacement.yaw_rad, steps[0].displacement.yaw_rad);
    EXPECT_EQ(cv::countNonZero(s.depth != steps[0].depth), 0);
  }
  NavFrame millimetres = metres;
  metres.depth.convertTo(millimetres.depth, CV_16U, 1000.0);
  Navigator nav = topologicalNavigator();
  const NavStep mm = nav.step(millimetres);
  EXPECT_NEAR(mm.depth.at<float>(200, 10), metres.depth.at<float>(200, 10), 5e-4);  // half a millimetre
}

TEST(Navigator, AnyResolutionWithItsIntrinsics) {
  Navigator nav = topologicalNavigator();
  const NavFrame native = frameAt(24);
  NavFrame big;
  cv::resize(native.image, big.image, {640, 480}, 0, 0, cv::INTER_NEAREST);
  cv::resize(native.depth, big.depth, {640, 480}, 0, 0, cv::INTER_NEAREST);
  cv::resize(native.instances, big.instances, {640, 480}, 0, 0, cv::INTER_NEAREST);
  const Intrinsics k = Intrinsics::fromConfig(nav.config().camera);
  big.intrinsics = Intrinsics{2 * k.fx, 2 * k.fy, 2 * k.cx + 0.5, 2 * k.cy + 0.5, 640, 480};
  const NavStep s = nav.step(big);
  EXPECT_EQ(s.goal.costs.cols, 640);
  EXPECT_EQ(s.traversable.rows, 480);
  EXPECT_NE(s.localization, LocalizationStatus::kLost);  // the gt matcher still associates the objects
  EXPECT_EQ(nav.step(native).goal.costs.cols, 320);      // and back to the configured camera
  NavFrame unannounced = big;
  unannounced.intrinsics.reset();  // another size without its intrinsics
  EXPECT_THROW(nav.step(unannounced), Error);
}

TEST(Navigator, GroundTruthSourcesFromInstanceIdsAndGeodesics) {
  const auto& f = fixture();
  NavigatorConfig config = test::gtTopologicalConfig(f);
  config.goal_source = GoalSourceKind::kGtTopological;
  Navigator gt_topo(config, f.map, NavGoal::instance(f.run.goal_instance_id), NavContext{&f.categories});
  const NavStep t = gt_topo.step(frameAt(0));
  EXPECT_TRUE(t.segments.empty());  // no segmentation: association by instance id
  ASSERT_TRUE(t.path_length.has_value());
  EXPECT_GT(*t.path_length, 0);
  EXPECT_FALSE(t.arrived);
  const NavStep at_goal = gt_topo.step(frameAt((f.map->map().imageCount() - 1) * f.run.config.step_px));
  EXPECT_EQ(at_goal.path_length, 0);
  EXPECT_TRUE(at_goal.arrived);

  config.goal_source = GoalSourceKind::kGtMetric;
  OpenFloor floor(Vec3d(0.0, 0.0, -6.0));
  Navigator gt_metric(config, nullptr, NavGoal::instance(f.run.goal_instance_id), NavContext{&f.categories, &floor});
  NavFrame frame = frameAt(0);
  frame.pose = Pose{};
  const NavStep m = gt_metric.step(frame);
  ASSERT_FALSE(m.goal.segments.empty());
  for (const auto& s : m.goal.segments) EXPECT_LT(s.cost, topomap::kUnknownCost) << "instance " << s.instance_id;
  frame.pose.reset();
  EXPECT_THROW(gt_metric.step(frame), Error);  // gt-metric needs the agent pose
  EXPECT_THROW(Navigator(config, nullptr, NavGoal::stored(), NavContext{&f.categories}), Error);  // and an oracle
}

TEST(Navigator, ControllerKindsAndMissingNeeds) {
  const auto& f = fixture();
  NavigatorConfig config = test::gtTopologicalConfig(f);
  config.controller = ControllerKind::kRoboHop;
  Navigator robohop = topologicalNavigator(config);
  EXPECT_EQ(robohop.step(frameAt(0)).control.acting, control::ActingController::kRoboHop);
  config.controller = ControllerKind::kTangoNoSwitch;
  Navigator noswitch = topologicalNavigator(config);
  for (int k = 0; k < 5; ++k)
    EXPECT_NE(noswitch.step(frameAt(k * 10)).control.acting, control::ActingController::kRoboHop);
  // The topological source needs a map; gt back-ends need the category table.
  EXPECT_THROW(Navigator(test::gtTopologicalConfig(f), nullptr, NavGoal::stored(), NavContext{&f.categories}), Error);
  EXPECT_THROW(Navigator(test::gtTopologicalConfig(f), f.map, NavGoal::instance(f.run.goal_instance_id)), Error);
  config.arrive_distance_m = -1;
  EXPECT_THROW(topologicalNavigator(config), Error);
}

TEST(MedianDepth, OfTheMaskedPixelsWithDepth) {
  cv::Mat depth(2, 4, CV_32FC1, cv::Scalar(0.f));
  depth.at<float>(0, 0) = 1.f, depth.at<float>(0, 1) = 3.f, depth.at<float>(0, 2) = 2.f;
  cv::Mat mask(2, 4, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(medianDepth(depth, mask), 2.0);  // zeros are no reading, not near
  EXPECT_FALSE(medianDepth(depth, cv::Mat::zeros(2, 4, CV_8UC1)).has_value());
  EXPECT_FALSE(medianDepth(depth, cv::Mat()).has_value());
}

}  // namespace
}  // namespace tango::nav
