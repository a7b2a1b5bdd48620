#include "topomap/topological_goal.hpp"

#include "core/error.hpp"

namespace tango::topomap {
namespace {
int checkedGoalImage(const TopoMap& map, int goal_node) {
  require(goal_node >= 0 && goal_node < map.graph.nodeCount(), "goal node {} outside 0..{}", goal_node,
          map.graph.nodeCount() - 1);
  return map.graph.node(goal_node).image;
}

Localizer makeLocalizer(const TopoMap& map, const perception::SegmentMatcher& matcher, int goal_image,
                        const LocalizerConfig& config, std::optional<int> start_image,
                        const MapLocalizationData* prepared) {
  if (prepared) return Localizer(map, matcher, prepared->features, goal_image, config, start_image, prepared->places);
  MapLocalizationData own = prepareLocalization(map, matcher);
  return Localizer(map, matcher, std::move(own.features), goal_image, config, start_image, std::move(own.places));
}
}  // namespace

TopologicalGoalSource::TopologicalGoalSource(const TopoMap& map, const perception::SegmentMatcher& matcher,
                                             int goal_node, const TopologicalGoalConfig& config,
                                             std::optional<int> start_image, const MapLocalizationData* prepared)
    : matcher_(&matcher),
      planner_(map.graph, goalTargets(map.graph, goal_node, config.planner.use_goal_nbrs)),
      localizer_(makeLocalizer(map, matcher, checkedGoalImage(map, goal_node), config.localizer, start_image,
                               prepared)) {}

GoalMask TopologicalGoalSource::step(const Observation& obs, const perception::Segments& segments) {
  return step(obs, matcher_->extract(obs, segments), segments);
}

GoalMask TopologicalGoalSource::step(const Observation& obs, std::shared_ptr<const perception::FrameFeatures> query,
                                     const perception::Segments& segments) {
  last_ = localizer_.localize(obs, std::move(query), segments);
  return topologicalGoalMask(segments, last_.matches, planner_, last_.lost());
}

GoalMask TopologicalGoalSource::step(std::shared_ptr<const perception::FrameFeatures> query,
                                     const perception::Segments& segments) {
  return step(Observation{}, std::move(query), segments);
}

}  // namespace tango::topomap
