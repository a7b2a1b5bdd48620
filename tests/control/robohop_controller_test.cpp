#include "control/robohop_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace tango::control {
namespace {

TEST(RoboHopCommand, EqualsAHandComputationOfEquationOne) {
  // Three inliers and one outlier, W = 320, tau 5, gain 1.
  const std::vector<SegmentCost> segs = {{2.0, 100.0, 50.0}, {4.0, 250.0, 80.0}, {6.0, 10.0, 30.0}, {99.0, 0.0, 0.0}};
  RoboHopDebug dbg;
  const Command cmd = roboHopCommand(segs, 320, RoboHopConfig{}, true, dbg);
  // l = (0, 0.5, 1) → w~ = exp(5), exp(2.5), exp(0); centre 160.
  const double w0 = std::exp(5.0), w1 = std::exp(2.5), w2 = 1.0, s = w0 + w1 + w2;
  const double x_off = (w0 * (100 - 160) + w1 * (250 - 160) + w2 * (10 - 160)) / s;
  EXPECT_EQ(dbg.inliers, 3);
  EXPECT_NEAR(dbg.x_offset_px, x_off, 1e-9);
  EXPECT_NEAR(cmd.yaw_rad, x_off / 160.0, 1e-12);  // yaw = -omega = gain * x_off / (W/2)
  EXPECT_LT(cmd.yaw_rad, 0.0);                      // cheapest segment left of centre → turn left
  EXPECT_DOUBLE_EQ(cmd.v_m, 0.05);
  EXPECT_EQ(dbg.weights[3], 0.0);
}

TEST(RoboHopCommand, GoalToTheRightTurnsRight) {
  const std::vector<SegmentCost> segs = {{0.0, 300.0, 100.0}, {5.0, 20.0, 100.0}};
  RoboHopDebug dbg;
  EXPECT_GT(roboHopCommand(segs, 320, RoboHopConfig{}, false, dbg).yaw_rad, 0.0);
}

TEST(RoboHopCommand, DegenerateWithAtMostOneInlier) {
  RoboHopDebug dbg;
  const std::vector<SegmentCost> one = {{1.0, 300.0, 100.0}, {100.0, 20.0, 100.0}};
  const Command cmd = roboHopCommand(one, 320, RoboHopConfig{}, false, dbg);
  EXPECT_TRUE(dbg.degenerate);
  EXPECT_DOUBLE_EQ(cmd.yaw_rad, -0.1);  // reference omega = 0.1 → theta = -0.1 (turn left)
  EXPECT_DOUBLE_EQ(cmd.v_m, 0.0);
  EXPECT_TRUE(roboHopCommand({}, 320, RoboHopConfig{}, false, dbg).yaw_rad == -0.1);
}

TEST(RoboHopCommand, EqualCostsSumInReferenceModeAverageOtherwise) {
  const std::vector<SegmentCost> segs = {{3.0, 200.0, 0.0}, {3.0, 220.0, 0.0}};
  RoboHopDebug dbg;
  // Reference: weights 1, unnormalised: x_off = 40 + 60 = 100 → 100 / 160.
  EXPECT_NEAR(roboHopCommand(segs, 320, RoboHopConfig{}, true, dbg).yaw_rad, 100.0 / 160.0, 1e-12);
  // Fixed: mean offset from the optical axis (W-1)/2 = 159.5: (40.5 + 60.5) / 2 / 160.
  EXPECT_NEAR(roboHopCommand(segs, 320, RoboHopConfig{}, false, dbg).yaw_rad, 50.5 / 160.0, 1e-12);
}

TEST(RoboHopCommand, RejectsNonFiniteSegments) {
  RoboHopDebug dbg;
  EXPECT_THROW(roboHopCommand({{NAN, 1, 1}, {1, 2, 2}}, 320, RoboHopConfig{}, false, dbg), Error);
  EXPECT_THROW(roboHopCommand({{1, INFINITY, 1}, {1, 2, 2}}, 320, RoboHopConfig{}, false, dbg), Error);
  EXPECT_THROW(roboHopCommand({}, 1, RoboHopConfig{}, false, dbg), Error);
}

// Before: a centroid at x = 1e22 gave a yaw of ~1e20 rad (the offset is unbounded).
TEST(RoboHopCommand, RejectsCentroidsOutsideTheImage) {
  RoboHopDebug dbg;
  for (const SegmentCost& bad : {SegmentCost{1, 1e22, 10}, SegmentCost{1, -0.5, 10}, SegmentCost{1, 319.5, 10},
                                 SegmentCost{1, 10, -1}, SegmentCost{150, 400, 10}})  // outliers too
    EXPECT_THROW(roboHopCommand({bad, {2, 20, 20}}, 320, RoboHopConfig{}, false, dbg), Error) << bad.x;
  // The image's first and last columns are valid centroids: |yaw| <= gain.
  const Command edge = roboHopCommand({{0, 319, 10}, {5, 0, 10}}, 320, RoboHopConfig{}, false, dbg);
  EXPECT_LE(std::abs(edge.yaw_rad), RoboHopConfig{}.gain);
}

TEST(SegmentsFromGoalMask, OneSegmentPerConnectedRegionOfEqualValue) {
  cv::Mat g(4, 6, CV_32FC1, cv::Scalar(100));
  g(cv::Rect(0, 0, 2, 2)).setTo(1.0f);  // cols 0-1, rows 0-1
  g(cv::Rect(4, 2, 2, 2)).setTo(1.0f);  // same value, not connected
  const auto segs = segmentsFromGoalMask(g);
  ASSERT_EQ(segs.size(), 3u);  // two cost-1 regions and the background
  EXPECT_EQ(segs[0].cost, 1.0);
  EXPECT_DOUBLE_EQ(segs[0].x, 0.5);
  EXPECT_DOUBLE_EQ(segs[0].y, 0.5);
  EXPECT_EQ(segs[1].cost, 100.0);
  EXPECT_EQ(segs[2].cost, 1.0);
  EXPECT_DOUBLE_EQ(segs[2].x, 4.5);
}

TEST(SegmentsFromInstances, CostAtTheFirstPixelCentroidOverAllPixels) {
  cv::Mat ids(3, 4, CV_32SC1, cv::Scalar(0)), g(3, 4, CV_32FC1, cv::Scalar(7));
  ids.at<int>(0, 3) = 5;
  ids.at<int>(2, 1) = 5;
  g.at<float>(0, 3) = 2.0f;  // first pixel of instance 5
  g.at<float>(2, 1) = 9.0f;
  const auto segs = segmentsFromInstances(ids, g);
  ASSERT_EQ(segs.size(), 2u);  // ids 0 and 5, ascending
  EXPECT_EQ(segs[1].cost, 2.0);
  EXPECT_DOUBLE_EQ(segs[1].x, 2.0);
  EXPECT_DOUBLE_EQ(segs[1].y, 1.0);
  EXPECT_THROW(segmentsFromInstances(ids(cv::Rect(0, 0, 2, 2)).clone(), g), Error);
  EXPECT_THROW(segmentsFromInstances(cv::Mat(3, 4, CV_8UC1), g), Error);
}

TEST(RoboHopController, NeverLatchesVelocityAfterADegenerateStep) {
  RoboHopController c;
  ControlInput in;
  in.goal_mask = cv::Mat(10, 20, CV_32FC1, cv::Scalar(100));
  in.segments = std::vector<SegmentCost>{};
  EXPECT_DOUBLE_EQ(c.step(in).command.v_m, 0.0);  // degenerate
  in.segments = std::vector<SegmentCost>{{1.0, 15.0, 5.0}, {2.0, 3.0, 5.0}};
  const ControlOutput out = c.step(in);
  EXPECT_DOUBLE_EQ(out.command.v_m, 0.05);  // the reference would stay at 0 (docs/reference.md §12.7)
  EXPECT_EQ(out.acting, ActingController::kRoboHop);
  EXPECT_THROW(c.step(ControlInput{}), Error);
}

}  // namespace
}  // namespace tango::control
