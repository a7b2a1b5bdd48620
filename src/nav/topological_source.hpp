#pragma once
// The topological goal source (no ground truth, docs/reference.md §10.3): the view's segments are
// localised in the map by the map's matcher (topomap::TopologicalGoalSource), the matched
// nodes' path lengths paint the goal mask. The map's features come from the NavMap, so a
// new goal or episode extracts nothing again.
#include <memory>
#include <optional>

#include "nav/goal_source.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::nav {

// Keeps a reference to `map`. tango::Error if goal_node is not a node of it.
std::unique_ptr<GoalSource> makeTopologicalSource(const NavMap& map, int goal_node,
                                                  const topomap::TopologicalGoalConfig& config,
                                                  std::optional<int> start_image);

}  // namespace tango::nav
