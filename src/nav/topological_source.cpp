#include "nav/topological_source.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace tango::nav {
namespace {

class TopologicalSource final : public GoalSource {
 public:
  TopologicalSource(const NavMap& map, int goal_node, const topomap::TopologicalGoalConfig& config,
                    std::optional<int> start_image)
      : map_(&map), goal_node_(goal_node), config_(config) {
    reset(start_image);
  }
  bool needsSegments() const override { return true; }
  bool pairsSteer() const override { return true; }

  void reset(std::optional<int> start_image) override {
    source_.emplace(map_->map(), map_->matcher(), goal_node_, config_, start_image, &map_->localization());
  }

  GoalStep step(const GoalFrame& frame) override {
    GoalStep out;
    out.mask = source_->step(frame.obs, frame.segments);
    const topomap::LocalizeResult& loc = source_->lastLocalization();
    out.image = loc.image;
    out.confidence = loc.confidence;
    switch (loc.status) {
      case topomap::LocalizeStatus::kLocalized: out.status = LocalizationStatus::kLocalized; break;
      case topomap::LocalizeStatus::kRelocalized: out.status = LocalizationStatus::kRelocalized; break;
      case topomap::LocalizeStatus::kTracked: out.status = LocalizationStatus::kTracked; break;
      case topomap::LocalizeStatus::kLost:
      case topomap::LocalizeStatus::kNoSegments: out.status = LocalizationStatus::kLost; break;
    }
    if (loc.lost()) return out;
    const topomap::GlobalPlanner& planner = source_->planner();
    int best = topomap::kUnreachable;
    for (const auto& m : loc.matches) {
      const int d = planner.distance(m.node);
      if (d != topomap::kUnreachable && (best == topomap::kUnreachable || d < best)) best = d;
    }
    if (best != topomap::kUnreachable) out.path_length = best;
    // The goal in view: the segments of path length 0, i.e. matched to the planner's targets
    // (the goal node, its same-image neighbours with use_goal_nbrs) or to nodes joined to them
    // by inter-image edges, the same objects in earlier teach images; what the controller
    // steers to. It counts as at the goal image when the estimate's localisation window
    // (loc_radius images) reaches that image; not the window searched, which is the whole
    // map on a first step without a start image.
    for (const auto& seg : out.mask.segments) {
      if (seg.cost != 0.f) continue;
      const perception::Segment& s = frame.segments.items.at(static_cast<std::size_t>(seg.segment));
      if (out.goal_pixels.empty()) out.goal_pixels = cv::Mat::zeros(frame.segments.height, frame.segments.width, CV_8UC1);
      out.goal_pixels(s.bbox).setTo(255, s.mask);
    }
    const int goal_image = map_->map().graph.node(goal_node_).image;
    out.at_goal_image = goal_image - loc.image <= config_.localizer.loc_radius && !out.goal_pixels.empty();
    return out;
  }

 private:
  const NavMap* map_;
  int goal_node_;
  topomap::TopologicalGoalConfig config_;
  std::optional<topomap::TopologicalGoalSource> source_;
};

}  // namespace

std::unique_ptr<GoalSource> makeTopologicalSource(const NavMap& map, int goal_node,
                                                  const topomap::TopologicalGoalConfig& config,
                                                  std::optional<int> start_image) {
  return std::make_unique<TopologicalSource>(map, goal_node, config, start_image);
}

}  // namespace tango::nav
