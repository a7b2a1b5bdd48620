// The one place that knows every goal source: adding one means an enum value, its name
// and a branch here.
#include "core/error.hpp"
#include "nav/goal_source.hpp"
#include "nav/gt_goal_sources.hpp"
#include "nav/topological_source.hpp"

namespace tango::nav {

std::unique_ptr<GoalSource> makeGoalSource(const NavigatorConfig& config, const GoalSourceContext& context,
                                           const NavGoal& goal, std::optional<int> start_image) {
  const std::string& kind = enumName(config.goal_source);
  switch (config.goal_source) {
    case GoalSourceKind::kGtMetric: {
      require(context.geodesic != nullptr, "goal source {}: needs the simulator's geodesic distances", kind);
      // The goal object is known for arrival when the goal names it (or a map node shows it).
      std::uint32_t goal_id = goal.kind == NavGoal::Kind::kInstance ? goal.instance_id : 0;
      if (goal_id == 0 && context.map) goal_id = resolveGoal(context.map->map(), goal, context.categories).instance_id;
      std::vector<std::uint32_t> excluded;
      if (context.categories) excluded = context.categories->idsOf(config.gt_metric.excluded_categories);
      return makeGtMetricSource(config.gt_metric, *context.geodesic, std::move(excluded), goal_id);
    }
    case GoalSourceKind::kGtTopological: {
      require(context.map != nullptr, "goal source {}: needs a map (built with gt perception)", kind);
      const topomap::TopoMap& map = context.map->map();
      const std::uint32_t goal_id = goal.kind == NavGoal::Kind::kInstance
                                        ? goal.instance_id
                                        : resolveGoal(map, goal, context.categories).instance_id;
      require(goal_id != 0, "goal source {}: goal {} shows no simulator instance (map built with gt perception?)",
              kind, goal.describe());
      std::vector<std::uint32_t> bad;
      if (context.categories) bad = context.categories->idsOf(badGoalCategories());
      return makeGtTopologicalSource(map.graph, goal_id, bad);
    }
    case GoalSourceKind::kTopological: {
      require(context.map != nullptr, "goal source {}: needs a map", kind);
      const ResolvedGoal resolved = resolveGoal(context.map->map(), goal, context.categories);
      return makeTopologicalSource(*context.map, resolved.node, config.topological, start_image);
    }
  }
  fail("goal source {}: not built into this tango", kind);
}

}  // namespace tango::nav
