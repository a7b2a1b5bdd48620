#include "topomap/global_planner.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::topomap {

std::optional<GoalNode> selectGoalNode(const TopoMap& map, int goal_image, const cv::Mat& goal_mask) {
  require(goal_image >= 0 && goal_image < map.imageCount(), "goal image {} outside 0..{}", goal_image,
          map.imageCount() - 1);
  require(!goal_mask.empty() && goal_mask.type() == CV_8UC1, "goal mask: expected a non-empty CV_8UC1 mask");
  const auto& segs = map.segments[goal_image];
  cv::Mat mask = goal_mask;
  if (mask.cols != segs.width || mask.rows != segs.height)
    cv::resize(goal_mask, mask, cv::Size(segs.width, segs.height), 0, 0, cv::INTER_NEAREST);
  const int goal_area = cv::countNonZero(mask);
  std::optional<GoalNode> best;
  for (std::size_t j = 0; j < segs.size(); ++j) {
    const auto& s = segs.items[j];
    const int inter = cv::countNonZero(mask(s.bbox) & s.mask);
    const int uni = goal_area + s.area - inter;
    const double iou = uni > 0 ? static_cast<double>(inter) / uni : 0.0;
    if (iou > 0.0 && (!best || iou > best->iou))  // first index on ties, like argmax
      best = GoalNode{map.graph.nodeOf(goal_image, static_cast<int>(j)), iou};
  }
  return best;
}

std::optional<int> lastNodeOfInstance(const ObjectGraph& graph, std::uint32_t instance_id) {
  if (instance_id == 0) return std::nullopt;
  for (int n = graph.nodeCount() - 1; n >= 0; --n)
    if (graph.node(n).instance_id == instance_id) return n;
  return std::nullopt;
}

std::vector<int> goalTargets(const ObjectGraph& graph, int goal_node, bool use_goal_nbrs) {
  require(goal_node >= 0 && goal_node < graph.nodeCount(), "goal node {} outside 0..{}", goal_node,
          graph.nodeCount() - 1);
  std::vector<int> targets{goal_node};
  if (use_goal_nbrs) {
    const int image = graph.node(goal_node).image;
    for (const auto& nb : graph.neighbours(goal_node))
      if (graph.node(nb.node).image == image) targets.push_back(nb.node);
  }
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  return targets;
}

GlobalPlanner::GlobalPlanner(const ObjectGraph& graph, std::vector<int> targets) : targets_(std::move(targets)) {
  require(!targets_.empty(), "global planner: empty goal target set");
  graphDistances(graph, targets_, distances_);
}

}  // namespace tango::topomap
