#include "topomap/goal_mask.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "topomap/topological_goal.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

perception::Segments twoOverlapping() {
  perception::Segments s;
  s.width = 10, s.height = 8;
  cv::Mat big(8, 10, CV_8UC1, cv::Scalar(0)), small(8, 10, CV_8UC1, cv::Scalar(0));
  big(cv::Rect(0, 0, 6, 6)) = 255;
  small(cv::Rect(4, 4, 2, 2)) = 255;
  s.items = {perception::segmentFromMask(small), perception::segmentFromMask(big)};  // not area-ordered on purpose
  return s;
}

TEST(PaintSegmentCosts, SmallerSegmentsOverwriteLarger) {
  const auto s = twoOverlapping();
  cv::Mat out;
  const std::vector<float> costs{2.f, 7.f};
  paintSegmentCosts(s, costs, kUnmatchedCost, out);
  ASSERT_EQ(out.type(), CV_32FC1);
  EXPECT_EQ(out.at<float>(5, 5), 2.f);  // the small one wins the overlap
  EXPECT_EQ(out.at<float>(1, 1), 7.f);
  EXPECT_EQ(out.at<float>(7, 9), kUnmatchedCost);
  const std::vector<float> wrong{1.f};
  EXPECT_THROW(paintSegmentCosts(s, wrong, 0.f, out), Error);
}

TEST(TopologicalGoalMask, MinimumOverMatchesAndUnmatchedIs100) {
  // Graph: image 0 nodes {0, 1}, image 1 node {2}; 0-1 intra, 1=2 inter. Goal = 2.
  std::vector<MapNode> nodes(3);
  nodes[1].segment = 1;
  nodes[2].image = 1;
  const ObjectGraph g(2, nodes, {{0, 1, EdgeKind::kIntra}, {1, 2, EdgeKind::kInter}});
  const GlobalPlanner planner(g, {2});
  perception::Segments q = twoOverlapping();
  q.items.push_back(perception::segmentFromMask([] {
    cv::Mat m(8, 10, CV_8UC1, cv::Scalar(0));
    m(cv::Rect(8, 0, 2, 2)) = 255;
    return m;
  }()));
  const std::vector<NodeMatch> matches{{1, 0}, {1, 1}, {0, 0}};  // segment 1 → nodes 0 (cost 1) and 1 (cost 0)
  const GoalMask m = topologicalGoalMask(q, matches, planner, false);
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_EQ(m.segments[0].cost, 1.f);
  EXPECT_EQ(m.segments[1].cost, 0.f);
  EXPECT_EQ(m.segments[2].cost, kUnmatchedCost);
  ASSERT_EQ(m.pairs.size(), 3u);
  EXPECT_EQ(m.pairs[0].cost, 1.f);
  EXPECT_EQ(m.pairs[1].cost, 0.f);
  EXPECT_EQ(m.costs.at<float>(1, 8), kUnmatchedCost);
  EXPECT_EQ(m.costs.at<float>(5, 5), 1.f);  // small segment 0 over big segment 1
  EXPECT_EQ(m.costs.at<float>(0, 0), 0.f);
  const GoalMask lost = topologicalGoalMask(q, matches, planner, true);
  EXPECT_TRUE(lost.lost);
  EXPECT_EQ(cv::countNonZero(lost.costs != kUnmatchedCost), 0);
  EXPECT_TRUE(lost.pairs.empty());
  const std::vector<NodeMatch> bad{{5, 0}};
  EXPECT_THROW(topologicalGoalMask(q, bad, planner, false), Error);
}

TEST(CostOfDistance, UnreachableIsUnknown) {
  EXPECT_EQ(costOfDistance(3), 3.f);
  EXPECT_EQ(costOfDistance(kUnreachable), kUnknownCost);
  EXPECT_EQ(costOfDistance(99), kUnknownCost);
}

// Along the teach run the best visible goal cost never increases, and the goal view
// contains a zero-cost segment (the goal itself). The robot replays the run at a
// quarter image per step (the controller's 0.05 m/step against ~0.2 m between teach
// images, docs/reference.md §11.7, §2.2).
TEST(TopologicalGoalSource, GoalCostsAreMonotoneAlongTheTeachRun) {
  const auto f = test::makeGtFixture(40);
  const int last = f.map.imageCount() - 1;
  const cv::Mat goal_mask = f.run.frames[last].instances == static_cast<int>(f.run.goal_instance_id);
  const int goal = selectGoalNode(f.map, last, goal_mask)->node;
  TopologicalGoalSource source(f.map, *f.matcher, goal, {}, 0);
  float previous = kUnknownCost;
  int decreases = 0;
  const int steps_per_image = 4;
  for (int j = 0; j <= last * steps_per_image; ++j) {
    const Observation obs = renderSyntheticView(f.run, j * f.run.config.step_px / steps_per_image);
    const GoalMask m = source.step(obs, f.segmenter->segment(obs));
    ASSERT_FALSE(m.lost) << j;
    float best = kUnmatchedCost;
    for (const auto& s : m.segments) best = std::min(best, s.cost);
    double lo, hi;
    cv::minMaxLoc(m.costs, &lo, &hi);
    EXPECT_FLOAT_EQ(static_cast<float>(lo), best);
    EXPECT_LE(best, previous) << "step " << j << " localised at " << source.lastLocalization().image;
    decreases += best < previous;
    previous = best;
  }
  EXPECT_EQ(previous, 0.f);
  EXPECT_GT(decreases, 2);  // the costs actually fall on the way, not flat
}

}  // namespace
}  // namespace tango::topomap
