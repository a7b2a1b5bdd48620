#include "control/grid_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::control {
namespace {

bool isEightConnected(const std::vector<BevCell>& p) {
  for (std::size_t i = 1; i < p.size(); ++i)
    if (std::abs(p[i].row - p[i - 1].row) > 1 || std::abs(p[i].col - p[i - 1].col) > 1 || p[i] == p[i - 1])
      return false;
  return true;
}

TEST(GridPlanner, StraightLineOnAFreeGrid) {
  const cv::Mat cost(20, 20, CV_32FC1, cv::Scalar(0));
  GridPlanner planner;
  const auto& path = planner.plan(cost, {0, 10}, {15, 10}, EdgeCostRule::kEnteredCell);
  ASSERT_EQ(path.size(), 16u);
  for (const BevCell& c : path) EXPECT_EQ(c.col, 10);
  EXPECT_DOUBLE_EQ(planner.pathCost(), 15.0);  // 15 unit steps at zero cost
}

TEST(GridPlanner, DetoursThroughTheGapInAWall) {
  cv::Mat cost(20, 20, CV_32FC1, cv::Scalar(0));
  cost.row(8).setTo(1000);
  cost.at<float>(8, 17) = 0;  // a gap at col 17
  GridPlanner planner;
  for (auto rule : {EdgeCostRule::kEnteredCell, EdgeCostRule::kReferenceLowerIndex}) {
    const auto path = planner.plan(cost, {0, 3}, {16, 3}, rule);
    EXPECT_TRUE(isEightConnected(path));
    EXPECT_EQ(path.front(), (BevCell{0, 3}));
    EXPECT_EQ(path.back(), (BevCell{16, 3}));
    bool through_gap = false;
    for (const BevCell& c : path) {
      if (c.row == 8) through_gap = c.col == 17;
    }
    EXPECT_TRUE(through_gap);
    EXPECT_LT(planner.pathCost(), 1000.0);
  }
}

TEST(GridPlanner, ReferenceRuleChargesTheLowerIndexCell) {
  // Two cells: the edge weight is cost[lower row-major index] + 1 in both directions.
  cv::Mat cost(1, 2, CV_32FC1);
  cost.at<float>(0, 0) = 5;
  cost.at<float>(0, 1) = 9;
  GridPlanner planner;
  planner.plan(cost, {0, 0}, {0, 1}, EdgeCostRule::kReferenceLowerIndex);
  EXPECT_DOUBLE_EQ(planner.pathCost(), 6.0);
  planner.plan(cost, {0, 1}, {0, 0}, EdgeCostRule::kReferenceLowerIndex);
  EXPECT_DOUBLE_EQ(planner.pathCost(), 6.0);
  planner.plan(cost, {0, 0}, {0, 1}, EdgeCostRule::kEnteredCell);
  EXPECT_DOUBLE_EQ(planner.pathCost(), 10.0);
}

TEST(GridPlanner, TiesFollowTheNetworkxScanOrder) {
  // Zero costs, goal one row up and two cols right: two equal-length paths (1 + sqrt 2),
  // straight then diagonal via (row 0, col 1) or diagonal then straight via (1, 1). (0, 1)
  // is settled first (distance 1 < sqrt 2) and reaches the goal first; the later equal
  // distance through (1, 1) does not replace it (networkx updates only on strictly less).
  const cv::Mat cost(3, 3, CV_32FC1, cv::Scalar(0));
  GridPlanner planner;
  const auto path = planner.plan(cost, {0, 0}, {1, 2}, EdgeCostRule::kReferenceLowerIndex);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1], (BevCell{0, 1}));  // straight first, then the diagonal
}

TEST(GridPlanner, RepeatedCallsGiveTheSamePath) {
  cv::Mat cost(40, 40, CV_32FC1);
  cv::RNG rng(3);
  rng.fill(cost, cv::RNG::UNIFORM, 0.0, 50.0);
  GridPlanner planner;
  const auto a = planner.plan(cost, {0, 20}, {39, 5}, EdgeCostRule::kEnteredCell);
  const auto b = planner.plan(cost, {0, 20}, {39, 5}, EdgeCostRule::kEnteredCell);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(isEightConnected(a));
}

TEST(GridPlanner, StartEqualsGoalIsOneCell) {
  const cv::Mat cost(5, 5, CV_32FC1, cv::Scalar(0));
  GridPlanner planner;
  EXPECT_EQ(planner.plan(cost, {2, 2}, {2, 2}, EdgeCostRule::kEnteredCell).size(), 1u);
}

TEST(GridPlanner, RejectsBadInput) {
  GridPlanner planner;
  const cv::Mat cost(5, 5, CV_32FC1, cv::Scalar(0));
  EXPECT_THROW(planner.plan(cv::Mat(), {0, 0}, {1, 1}, EdgeCostRule::kEnteredCell), Error);
  EXPECT_THROW(planner.plan(cv::Mat(5, 5, CV_8UC1), {0, 0}, {1, 1}, EdgeCostRule::kEnteredCell), Error);
  EXPECT_THROW(planner.plan(cost, {0, 0}, {5, 1}, EdgeCostRule::kEnteredCell), Error);
  EXPECT_THROW(planner.plan(cost, {-1, 0}, {1, 1}, EdgeCostRule::kEnteredCell), Error);
  cv::Mat bad = cost.clone();
  bad.at<float>(2, 2) = -1;
  EXPECT_THROW(planner.plan(bad, {0, 0}, {1, 1}, EdgeCostRule::kEnteredCell), Error);
  bad.at<float>(2, 2) = NAN;
  EXPECT_THROW(planner.plan(bad, {0, 0}, {1, 1}, EdgeCostRule::kEnteredCell), Error);
}

}  // namespace
}  // namespace tango::control
