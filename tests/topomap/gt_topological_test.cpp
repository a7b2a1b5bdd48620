#include "topomap/gt_topological.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "topomap/global_planner.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

TEST(GtTopological, InstanceCostIsTheMinimumOverItsNodes) {
  const auto f = test::makeGtFixture(30);
  const GtTopologicalGoal goal(f.map.graph, f.run.goal_instance_id);
  EXPECT_EQ(goal.goalNode(), *lastNodeOfInstance(f.map.graph, f.run.goal_instance_id));
  const int target = goal.goalNode();
  const auto dist = graphDistances(f.map.graph, std::span<const int>(&target, 1));
  std::map<std::uint32_t, int> expected;
  for (int n = 0; n < f.map.graph.nodeCount(); ++n) {
    const auto id = f.map.graph.node(n).instance_id;
    expected[id] = expected.count(id) ? std::min(expected[id], dist[n]) : dist[n];
  }
  for (const auto& [id, d] : expected) EXPECT_EQ(goal.instanceCost(id), costOfDistance(d)) << id;
  EXPECT_EQ(goal.instanceCost(f.run.goal_instance_id), 0.f);
  EXPECT_EQ(goal.instanceCost(0), kUnknownCost);
  EXPECT_EQ(goal.instanceCost(123456), kUnknownCost);  // not in the map
}

TEST(GtTopological, GoalMaskPaintsPixelsAndListsInstances) {
  const auto f = test::makeGtFixture(30);
  const std::uint32_t ceiling = f.run.objects.front().id;  // pretend the first object is a ceiling
  const GtTopologicalGoal goal(f.map.graph, f.run.goal_instance_id, {ceiling});
  EXPECT_EQ(goal.instanceCost(ceiling), kUnknownCost);
  const Observation obs = renderSyntheticView(f.run, 10 * f.run.config.step_px + 5);
  const GoalMask m = goal.goalMask(obs.instances);
  for (int r = 0; r < obs.instances.rows; r += 7)
    for (int c = 0; c < obs.instances.cols; c += 7) {
      const int id = obs.instances.at<int>(r, c);
      EXPECT_EQ(m.costs.at<float>(r, c), goal.instanceCost(static_cast<std::uint32_t>(id)));
    }
  EXPECT_FALSE(m.segments.empty());
  for (const auto& s : m.segments) EXPECT_EQ(s.cost, goal.instanceCost(s.instance_id));
  EXPECT_THROW(goal.goalMask(cv::Mat()), Error);
  EXPECT_THROW(GtTopologicalGoal(f.map.graph, 424242), Error);
}

}  // namespace
}  // namespace tango::topomap
