#include "topomap/gt_topological.hpp"

#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "topomap/global_planner.hpp"

namespace tango::topomap {

GtTopologicalGoal::GtTopologicalGoal(const ObjectGraph& graph, std::uint32_t goal_instance_id,
                                     const std::vector<std::uint32_t>& bad_goal_ids)
    : bad_goal_ids_(bad_goal_ids.begin(), bad_goal_ids.end()) {
  const auto goal = lastNodeOfInstance(graph, goal_instance_id);
  require(goal.has_value(), "gt-topological: no map node shows goal instance {}", goal_instance_id);
  goal_node_ = *goal;
  const int target = goal_node_;
  const std::vector<int> dist = graphDistances(graph, std::span<const int>(&target, 1));
  for (int n = 0; n < graph.nodeCount(); ++n) {
    const std::uint32_t id = graph.node(n).instance_id;
    if (id == 0) continue;
    auto [it, inserted] = instance_distance_.emplace(id, dist[n]);
    if (!inserted) it->second = std::min(it->second, dist[n]);
  }
}

float GtTopologicalGoal::instanceCost(std::uint32_t id) const {
  if (id == 0 || bad_goal_ids_.count(id)) return kUnknownCost;
  auto it = instance_distance_.find(id);
  return it == instance_distance_.end() ? kUnknownCost : costOfDistance(it->second);
}

GoalMask GtTopologicalGoal::goalMask(const cv::Mat& instances) const {
  require(!instances.empty() && instances.type() == CV_32SC1, "gt-topological: expected a CV_32SC1 instance image");
  GoalMask out;
  out.costs.create(instances.size(), CV_32FC1);
  struct Acc {
    double sx = 0, sy = 0;
    int n = 0;
  };
  std::map<std::int32_t, Acc> seen;  // ordered: deterministic segment list
  for (int r = 0; r < instances.rows; ++r) {
    const auto* in = instances.ptr<std::int32_t>(r);
    auto* o = out.costs.ptr<float>(r);
    std::int32_t last_id = -1;
    float last_cost = kUnknownCost;
    Acc* acc = nullptr;
    for (int c = 0; c < instances.cols; ++c) {
      if (in[c] != last_id) {  // runs of one id are common: look up once per run
        last_id = in[c];
        last_cost = last_id > 0 ? instanceCost(static_cast<std::uint32_t>(last_id)) : kUnknownCost;
        acc = last_id > 0 ? &seen[last_id] : nullptr;
      }
      o[c] = last_cost;
      if (acc) acc->sx += c, acc->sy += r, ++acc->n;
    }
  }
  for (const auto& [id, a] : seen)
    out.segments.push_back({-1, static_cast<std::uint32_t>(id), instanceCost(static_cast<std::uint32_t>(id)),
                            Vec2f(static_cast<float>(static_cast<int>(a.sx / a.n)),
                                  static_cast<float>(static_cast<int>(a.sy / a.n)))});
  return out;
}

}  // namespace tango::topomap
