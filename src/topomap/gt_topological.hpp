#pragma once
// `gt-topological` goal source (docs/reference.md §10.2): the map built from simulator instance ids,
// planning over its object graph, and the current view associated with the map by
// instance id (no localiser): an instance costs the minimum path length over the map
// nodes that show it.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "topomap/goal_mask.hpp"
#include "topomap/object_graph.hpp"

namespace tango::topomap {

class GtTopologicalGoal {
 public:
  // Goal node = the last node showing `goal_instance_id` (docs/reference.md §10.2); single-source
  // path lengths from it. `bad_goal_ids` (ceilings) always cost kUnknownCost.
  // tango::Error if no node shows the goal instance.
  GtTopologicalGoal(const ObjectGraph& graph, std::uint32_t goal_instance_id,
                    const std::vector<std::uint32_t>& bad_goal_ids = {});

  // Path length of an instance: min over its nodes; kUnknownCost if it is not in the
  // map, unreachable or a bad goal (the reference uses 255 there; both are >= 99).
  float instanceCost(std::uint32_t id) const;
  // Per-pixel costs from a CV_32SC1 instance image (instance 0 → kUnknownCost) and one
  // SegmentCost per visible instance id (segment = -1, centroid = its mean pixel).
  GoalMask goalMask(const cv::Mat& instances) const;
  int goalNode() const { return goal_node_; }

 private:
  int goal_node_ = -1;
  std::unordered_map<std::uint32_t, int> instance_distance_;
  std::unordered_set<std::uint32_t> bad_goal_ids_;
};

}  // namespace tango::topomap
