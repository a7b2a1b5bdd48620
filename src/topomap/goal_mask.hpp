#pragma once
// The goal mask both controllers consume (docs/reference.md §9.4): a per-pixel path length for the
// current view and per-segment (cost, centroid) lists. Values >= kUnknownCost (99)
// mean "no valid goal cost" (docs/reference.md §0).
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <span>
#include <vector>

#include "perception/segments.hpp"
#include "topomap/global_planner.hpp"
#include "topomap/localizer.hpp"

namespace tango::topomap {

inline constexpr float kUnknownCost = 99.f;    // no valid goal cost (unreachable, invalid, ceilings)
inline constexpr float kUnmatchedCost = 100.f;  // query segment without a map match (docs/reference.md §9.4 `max_pl`)

// A costed region of the current view: a query segment, or a visible instance for the
// ground-truth sources. RoboHop and the TANGO fallback steer towards these.
struct SegmentCost {
  int segment = -1;               // index in the query Segments (-1 if none)
  std::uint32_t instance_id = 0;  // simulator instance (gt sources), else 0
  float cost = kUnmatchedCost;    // path length
  Vec2f centroid{0.f, 0.f};       // integer-truncated mean pixel (x = col, y = row), docs/reference.md §9.4 step 6
};

struct GoalMask {
  cv::Mat costs;                      // CV_32FC1, image-sized, per-pixel path length
  std::vector<SegmentCost> segments;  // one per query segment / visible instance
  std::vector<SegmentCost> pairs;     // one per (query segment, map node) match (RoboHop input)
  bool lost = false;                  // localisation failed this step: everything unknown
};

// Path length of a graph distance as a goal cost: kUnknownCost if unreachable or >= 99.
float costOfDistance(int distance);

// Paints `costs[i]` over segment i's pixels in area-descending order (smaller segments
// overwrite larger ones), `background` elsewhere. Reuses `out` when it already has the
// right size and type. tango::Error if sizes disagree.
void paintSegmentCosts(const perception::Segments& segments, std::span<const float> costs, float background,
                       cv::Mat& out);

// docs/reference.md §9.4: per query segment the minimum path length over its matched map nodes
// (kUnmatchedCost if unmatched), painted over the view. This takes the true minimum;
// the reference's argmax trick can assign another pair's value (docs/reference.md §18.12). If
// `lost`, every cost is kUnmatchedCost.
GoalMask topologicalGoalMask(const perception::Segments& query, std::span<const NodeMatch> matches,
                             const GlobalPlanner& planner, bool lost);

}  // namespace tango::topomap
