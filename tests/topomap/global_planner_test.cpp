#include "topomap/global_planner.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

TEST(SelectGoalNode, PicksTheSegmentWithLargestIou) {
  const auto f = test::makeGtFixture(10);
  const int last = f.map.imageCount() - 1;
  const cv::Mat goal_mask = f.run.frames[last].instances == static_cast<int>(f.run.goal_instance_id);
  const auto goal = selectGoalNode(f.map, last, goal_mask);
  ASSERT_TRUE(goal.has_value());
  EXPECT_EQ(f.map.graph.node(goal->node).image, last);
  EXPECT_EQ(f.map.graph.node(goal->node).instance_id, f.run.goal_instance_id);
  EXPECT_DOUBLE_EQ(goal->iou, 1.0);  // gt segments are the instance masks themselves
  // Half-resolution masks are resized with nearest; the same node wins.
  cv::Mat half;
  cv::resize(goal_mask, half, cv::Size(160, 120), 0, 0, cv::INTER_NEAREST);
  EXPECT_EQ(selectGoalNode(f.map, last, half)->node, goal->node);
}

TEST(SelectGoalNode, NulloptWithoutOverlapAndErrorsOnBadInput) {
  const auto f = test::makeGtFixture(5);
  const cv::Mat empty(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(selectGoalNode(f.map, 4, empty).has_value());
  EXPECT_THROW(selectGoalNode(f.map, 5, empty), Error);
  EXPECT_THROW(selectGoalNode(f.map, 0, cv::Mat()), Error);
  EXPECT_THROW(selectGoalNode(f.map, 0, cv::Mat(240, 320, CV_32FC1)), Error);
}

TEST(GoalTargets, GoalPlusSameImageNeighbours) {
  const auto f = test::makeGtFixture(10);
  const int goal = f.map.graph.firstNode(9) + 1;
  const auto alone = goalTargets(f.map.graph, goal, false);
  EXPECT_EQ(alone, std::vector<int>{goal});
  const auto with = goalTargets(f.map.graph, goal, true);
  EXPECT_TRUE(std::binary_search(with.begin(), with.end(), goal));  // unlike the reference (docs/reference.md §18.11)
  int same_image_nbrs = 0;
  for (const auto& nb : f.map.graph.neighbours(goal)) same_image_nbrs += f.map.graph.node(nb.node).image == 9;
  EXPECT_EQ(static_cast<int>(with.size()), same_image_nbrs + 1);
  for (int t : with) EXPECT_EQ(f.map.graph.node(t).image, 9);
  EXPECT_THROW(goalTargets(f.map.graph, -1, true), Error);
}

TEST(GlobalPlanner, DistancesAreZeroAtTargetsAndLookupsMatchBfs) {
  const auto f = test::makeGtFixture(20);
  const int goal = *lastNodeOfInstance(f.map.graph, f.run.goal_instance_id);
  const GlobalPlanner planner(f.map.graph, goalTargets(f.map.graph, goal, true));
  for (int t : planner.targets()) EXPECT_EQ(planner.distance(t), 0);
  const auto bfs = graphDistances(f.map.graph, planner.targets());
  for (int n = 0; n < f.map.graph.nodeCount(); ++n) EXPECT_EQ(planner.distance(n), bfs[n]);
  // Nodes tied to a target by a free inter edge cost 0 too; an intra edge costs 1.
  for (int t : planner.targets())
    for (const auto& nb : f.map.graph.neighbours(t)) EXPECT_LE(planner.distance(nb.node), nb.weight);
  EXPECT_THROW(GlobalPlanner(f.map.graph, {}), Error);
}

TEST(LastNodeOfInstance, FindsTheLastOrNothing) {
  const auto f = test::makeGtFixture(6);
  const auto n = lastNodeOfInstance(f.map.graph, f.run.goal_instance_id);
  ASSERT_TRUE(n.has_value());
  for (int m = *n + 1; m < f.map.graph.nodeCount(); ++m) EXPECT_NE(f.map.graph.node(m).instance_id, f.run.goal_instance_id);
  EXPECT_FALSE(lastNodeOfInstance(f.map.graph, 0).has_value());
  EXPECT_FALSE(lastNodeOfInstance(f.map.graph, 999999).has_value());
}

}  // namespace
}  // namespace tango::topomap
