#pragma once
// Global planning over the object graph (docs/reference.md §9): pick the goal node, form the target
// set, compute every node's path length to it once per episode; per step a lookup.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/config_key.hpp"
#include "topomap/object_graph.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct PlannerConfig {
  // Target set = the goal node and its same-image (Delaunay) neighbours (docs/reference.md §9.2).
  bool use_goal_nbrs = true;
  void validate(const ConfigKey& = {}) const {}
  template <class V>
  void visit(V&& v) {
    v("use_goal_nbrs", use_goal_nbrs, "plan to the goal node and its same-image neighbours");
  }
};

struct GoalNode {
  int node = -1;     // graph node id
  double iou = 0.0;  // overlap with the goal mask that selected it
};

// docs/reference.md §9.1: among the nodes of `goal_image`, the one whose mask has the largest IoU
// with `goal_mask` (nonzero = goal; resized with nearest to the map's image size if
// needed); nullopt when no node overlaps it (the reference fails the episode there).
// tango::Error on a bad image index or an empty/non-8-bit mask.
std::optional<GoalNode> selectGoalNode(const TopoMap& map, int goal_image, const cv::Mat& goal_mask);

// docs/reference.md §10.2: the last node (highest id) showing `instance_id`; nullopt if none.
std::optional<int> lastNodeOfInstance(const ObjectGraph& graph, std::uint32_t instance_id);

// docs/reference.md §9.2 target set. With use_goal_nbrs the reference uses only the goal's
// same-image neighbours and leaves the goal itself out (docs/reference.md §18.11), which gives the
// goal segment cost 1 and crashes when it has no neighbour; here the goal node is
// always included (the intended behaviour), so the goal costs 0. Sorted, unique.
std::vector<int> goalTargets(const ObjectGraph& graph, int goal_node, bool use_goal_nbrs);

// Path lengths of every node to the target set, computed once (0-1 BFS); distance()
// is an O(1) lookup. kUnreachable where no path exists.
class GlobalPlanner {
 public:
  GlobalPlanner() = default;
  GlobalPlanner(const ObjectGraph& graph, std::vector<int> targets);
  int distance(int node) const { return distances_[static_cast<std::size_t>(node)]; }
  const std::vector<int>& distances() const { return distances_; }
  const std::vector<int>& targets() const { return targets_; }
  int nodeCount() const { return static_cast<int>(distances_.size()); }

 private:
  std::vector<int> targets_;
  std::vector<int> distances_;
};

}  // namespace tango::topomap
