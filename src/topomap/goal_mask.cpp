#include "topomap/goal_mask.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"

namespace tango::topomap {

float costOfDistance(int distance) {
  return (distance < 0 || distance >= static_cast<int>(kUnknownCost)) ? kUnknownCost : static_cast<float>(distance);
}

void paintSegmentCosts(const perception::Segments& segments, std::span<const float> costs, float background,
                       cv::Mat& out) {
  require(costs.size() == segments.size(), "goal mask: {} costs for {} segments", costs.size(), segments.size());
  require(segments.width > 0 && segments.height > 0, "goal mask: segments have no image size");
  out.create(segments.height, segments.width, CV_32FC1);
  out.setTo(background);
  // Segmenters return area-descending order already; sort anyway so a back-end that
  // does not still paints small-over-large.
  std::vector<std::size_t> order(segments.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return segments.items[a].area > segments.items[b].area; });
  for (auto i : order) {
    const auto& s = segments.items[i];
    out(s.bbox).setTo(costs[i], s.mask);
  }
}

namespace {
Vec2f truncatedCentroid(const perception::Segment& s) {
  return Vec2f(static_cast<float>(static_cast<int>(s.centroid.x())), static_cast<float>(static_cast<int>(s.centroid.y())));
}
}  // namespace

GoalMask topologicalGoalMask(const perception::Segments& query, std::span<const NodeMatch> matches,
                             const GlobalPlanner& planner, bool lost) {
  GoalMask mask;
  mask.lost = lost;
  std::vector<float> costs(query.size(), kUnmatchedCost);
  if (!lost) {
    mask.pairs.reserve(matches.size());
    for (const auto& m : matches) {
      require(m.query_segment >= 0 && m.query_segment < static_cast<int>(query.size()),
              "goal mask: match names query segment {} of {}", m.query_segment, query.size());
      require(m.node >= 0 && m.node < planner.nodeCount(), "goal mask: match names node {} of {}", m.node,
              planner.nodeCount());
      const float c = costOfDistance(planner.distance(m.node));
      costs[m.query_segment] = std::min(costs[m.query_segment], c);
      mask.pairs.push_back({m.query_segment, 0, c, truncatedCentroid(query.items[m.query_segment])});
    }
  }
  mask.segments.reserve(query.size());
  for (std::size_t i = 0; i < query.size(); ++i)
    mask.segments.push_back({static_cast<int>(i), query.items[i].instance_id, costs[i], truncatedCentroid(query.items[i])});
  if (query.width > 0 && query.height > 0) paintSegmentCosts(query, costs, kUnmatchedCost, mask.costs);
  return mask;
}

}  // namespace tango::topomap
