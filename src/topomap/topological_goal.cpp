#include "topomap/topological_goal.hpp"

#include "core/error.hpp"

namespace tango::topomap {
namespace {
int checkedGoalImage(const TopoMap& map, int goal_node) {
  require(goal_node >= 0 && goal_node < map.graph.nodeCount(), "goal node {} outside 0..{}", goal_node,
          map.graph.nodeCount() - 1);
  return map.graph.node(goal_node).image;
}
}  // namespace

TopologicalGoalSource::TopologicalGoalSource(const TopoMap& map, const perception::SegmentMatcher& matcher,
                                             int goal_node, const TopologicalGoalConfig& config,
                                             std::optional<int> start_image)
    : TopologicalGoalSource(map, matcher, extractMapFeatures(map, matcher), goal_node, config, start_image) {}

TopologicalGoalSource::TopologicalGoalSource(
    const TopoMap& map, const perception::SegmentMatcher& matcher,
    std::vector<std::shared_ptr<const perception::FrameFeatures>> map_features, int goal_node,
    const TopologicalGoalConfig& config, std::optional<int> start_image)
    : matcher_(&matcher),
      planner_(map.graph, goalTargets(map.graph, goal_node, config.planner.use_goal_nbrs)),
      localizer_(map, matcher, std::move(map_features), checkedGoalImage(map, goal_node), config.localizer,
                 start_image) {}

GoalMask TopologicalGoalSource::step(const Observation& obs, const perception::Segments& segments) {
  return step(*matcher_->extract(obs, segments), segments);
}

GoalMask TopologicalGoalSource::step(const perception::FrameFeatures& query, const perception::Segments& segments) {
  last_ = localizer_.localize(query, segments);
  return topologicalGoalMask(segments, last_.matches, planner_, last_.lost());
}

}  // namespace tango::topomap
