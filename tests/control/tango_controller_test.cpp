#include "control/tango_controller.hpp"

#include <gtest/gtest.h>

#include "control/test_scene.hpp"
#include "core/error.hpp"

namespace tango::control {
namespace {

using test::Box;
using test::Scene;

Intrinsics camera() { return Intrinsics::fromConfig(CameraConfig{}); }

// Walls at |x| in [1.5, 1.6] and a narrow goal post straight ahead (its left edge at x = 0,
// so its farthest-then-first pixel lies in the start column).
Scene corridor() {
  Scene s;
  s.boxes = {{-1.6, -1.5, 0.0, 9.0, 2.0}, {1.5, 1.6, 0.0, 9.0, 2.0}, {0.0, 0.12, 6.0, 6.3, 1.0, 0.0f}};
  return s;
}

TEST(TangoController, StraightCorridorGoalAheadGivesZeroYaw) {
  TangoController c(TangoControllerConfig{}, camera());
  const ControlOutput out = c.step(test::render(corridor(), camera()).input());
  ASSERT_EQ(out.acting, ActingController::kTango) << toString(out.reason);
  ASSERT_TRUE(out.tango.goal.goal_known);
  EXPECT_EQ(out.tango.goal.cell, (BevCell{45, 40}));  // floor(6 / 0.125) - 3, start column
  for (const BevCell& cell : out.tango.cells) EXPECT_EQ(cell.col, 40);
  EXPECT_NEAR(out.command.yaw_rad, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(out.command.v_m, 0.05);
}

TEST(TangoController, ObstacleAheadLeftBendsThePathRight) {
  Scene s;
  s.boxes = {{-0.8, 0.1, 1.0, 1.3, 0.6}, {0.0, 0.12, 3.0, 3.2, 2.0, 0.0f}};
  for (bool compat : {false, true}) {
    TangoControllerConfig cfg;
    cfg.reference_compat = compat;
    const Intrinsics k = controllerIntrinsics(CameraConfig{}, compat);
    TangoController c(cfg, k);
    test::Frame f = test::render(s, k);
    test::jitterDepth(f, 1e-4, 11);  // a unique farthest goal pixel (else the reference mixes tie indices)
    const ControlOutput out = c.step(f.input());
    ASSERT_EQ(out.acting, ActingController::kTango) << toString(out.reason);
    ASSERT_TRUE(out.tango.goal.goal_known);  // the 2 m goal post shows above the 0.6 m obstacle
    EXPECT_EQ(out.tango.goal.cell.row, 21);  // floor(3.0 / 0.125) - 3
    // Obstacle rows floor(1.0 / 0.125) - 3 = 5 to 7 cover cols up to floor(0.1 / 0.125) + 40 = 40.
    for (const BevCell& cell : out.tango.cells)
      if (cell.row >= 5 && cell.row <= 7) {
        EXPECT_GT(cell.col, 41) << "compat " << compat << " row " << cell.row;
      }
    EXPECT_GT(out.command.yaw_rad, 0.0) << "compat " << compat;  // turn right
  }
}

TEST(TangoController, GoalToTheLeftGivesNegativeYaw) {
  Scene s;
  s.boxes = {{-2.5, -2.0, 2.0, 2.5, 1.0, 0.0f}};
  TangoController c(TangoControllerConfig{}, camera());
  const ControlOutput out = c.step(test::render(s, camera()).input());
  ASSERT_EQ(out.acting, ActingController::kTango);
  ASSERT_TRUE(out.tango.goal.goal_known);
  EXPECT_LT(out.tango.goal.cell.col, 40);
  EXPECT_LT(out.command.yaw_rad, 0.0);
}

Scene noFloor() {
  Scene s;
  s.floor_traversable = false;
  s.boxes = {{1.0, 1.5, 3.0, 3.5, 1.0, 0.0f}, {-1.5, -1.0, 3.0, 3.5, 1.0, 5.0f}};
  return s;
}

TEST(TangoController, NoTraversableFloorHandsOverToRoboHop) {
  TangoController c(TangoControllerConfig{}, camera());
  const ControlOutput out = c.step(test::render(noFloor(), camera()).input());
  EXPECT_EQ(out.acting, ActingController::kRoboHop);
  EXPECT_EQ(out.reason, StepReason::kTooFewFreeCells);
  EXPECT_EQ(out.tango.free_cells, 0);
  EXPECT_TRUE(out.tango.cells.empty());
  EXPECT_EQ(out.robohop.inliers, 2);       // the two boxes; floor and void are 100
  EXPECT_GT(out.command.yaw_rad, 0.0);     // cost-0 box on the right
  EXPECT_DOUBLE_EQ(out.command.v_m, 0.01);  // the reference fallback speed (docs/reference.md §11.8)
}

TEST(TangoController, FallbackUsesGivenSegmentsAndItsOwnGains) {
  TangoControllerConfig cfg;
  cfg.fallback.gain = 0.4;
  cfg.fallback.tau = 5.0;
  TangoController c(cfg, camera());
  ControlInput in = test::render(noFloor(), camera()).input();
  in.segments = std::vector<SegmentCost>{{0.0, 300.0, 100.0}, {1.0, 100.0, 100.0}};
  const ControlOutput out = c.step(in);
  ASSERT_EQ(out.acting, ActingController::kRoboHop);
  const double w0 = std::exp(5.0), w1 = 1.0;
  const double x_off = (w0 * (300 - 159.5) + w1 * (100 - 159.5)) / (w0 + w1);
  EXPECT_NEAR(out.command.yaw_rad, 0.4 * x_off / 160.0, 1e-12);
}

TEST(TangoController, NoSwitchDrivesStraightWithoutSteering) {
  TangoControllerConfig cfg;
  cfg.auto_switch = false;
  TangoController c(cfg, camera());
  const ControlOutput out = c.step(test::render(noFloor(), camera()).input());
  EXPECT_EQ(out.acting, ActingController::kNone);
  EXPECT_EQ(out.reason, StepReason::kTooFewFreeCells);
  EXPECT_FALSE(out.fallback_allowed);
  EXPECT_DOUBLE_EQ(out.command.yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(out.command.v_m, 0.05);
}

TEST(TangoController, GoalWithoutDepthFallsBackInFixedMode) {
  test::Frame f = test::render(corridor(), camera());
  f.depth.setTo(0.0f, f.goal_mask == 0.0f);  // the goal post has no depth (e.g. beyond sensor range)
  TangoController c(TangoControllerConfig{}, camera());
  const ControlOutput out = c.step(f.input());
  EXPECT_EQ(out.reason, StepReason::kGoalWithoutDepth);
  EXPECT_EQ(out.acting, ActingController::kRoboHop);
}

TEST(TangoController, IsDeterministicAndResetClearsPidState) {
  TangoControllerConfig cfg;
  cfg.ki = 1.0;  // make the PID state visible
  const ControlInput in = test::render(corridor(), camera()).input();
  Scene left;
  left.boxes = {{-2.5, -2.0, 2.0, 2.5, 1.0, 0.0f}};
  const ControlInput in_left = test::render(left, camera()).input();
  TangoController a(cfg, camera()), b(cfg, camera());
  const double first = a.step(in_left).command.yaw_rad;
  EXPECT_EQ(first, b.step(in_left).command.yaw_rad);
  const double second = a.step(in_left).command.yaw_rad;
  EXPECT_NE(first, second);  // integral grows
  a.reset();
  EXPECT_EQ(a.step(in_left).command.yaw_rad, first);
  EXPECT_EQ(a.step(in).tango.cells, b.step(in).tango.cells);
}

TEST(TangoController, RejectsBadInput) {
  TangoController c(TangoControllerConfig{}, camera());
  const ControlInput good = test::render(corridor(), camera()).input();
  auto with = [&](auto edit) {
    ControlInput in = good;
    in.depth = good.depth.clone();
    edit(in);
    return in;
  };
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.depth.at<float>(5, 5) = NAN; })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.depth.at<float>(5, 5) = INFINITY; })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.depth.at<float>(5, 5) = -0.5f; })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.depth = cv::Mat(); })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.traversable = cv::Mat(); })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.goal_mask = cv::Mat(); })), Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.goal_mask = in.goal_mask(cv::Rect(0, 0, 100, 100)).clone(); })),
               Error);
  EXPECT_THROW(c.step(with([](ControlInput& in) { in.traversable = in.traversable.colRange(0, 300).clone(); })), Error);
  cv::Mat small(120, 160, CV_32FC1, cv::Scalar(1));
  EXPECT_THROW(c.step(with([&](ControlInput& in) {
                 in.depth = small;
                 in.goal_mask = small;
                 in.traversable = cv::Mat(120, 160, CV_8UC1, cv::Scalar(1));
               })),
               Error);  // intrinsics are 320x240
  TangoControllerConfig bad;
  bad.bev.cell_size_m = 0;
  EXPECT_THROW(TangoController(bad, camera()), Error);
  EXPECT_THROW(TangoController(TangoControllerConfig{}, Intrinsics{}), Error);
}

}  // namespace
}  // namespace tango::control
