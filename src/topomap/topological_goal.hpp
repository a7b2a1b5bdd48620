#pragma once
// The per-step topological goal source (`no-gt` flow, docs/reference.md §10.3): localise the view
// against the map, look up the matched nodes' path lengths, paint the goal mask.
// With the gt segmenter and matcher this is the object-graph planning of gt-topological
// driven through the same code as the predicted pipeline.
#include <memory>
#include <optional>

#include "core/config_key.hpp"
#include "perception/segment_matcher.hpp"
#include "topomap/global_planner.hpp"
#include "topomap/goal_mask.hpp"
#include "topomap/localizer.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct TopologicalGoalConfig {
  LocalizerConfig localizer;
  PlannerConfig planner;
  void validate(const ConfigKey& key = {}) const { localizer.validate(key / "localizer"); }
  template <class V>
  void visit(V&& v) {
    v("localizer", localizer, "localisation window and history (docs/reference.md §8)");
    v("planner", planner, "goal target set (docs/reference.md §9.2)");
  }
};

class TopologicalGoalSource {
 public:
  // Keeps references to map and matcher. The goal is `goal_node` (selectGoalNode or
  // the map's stored goal); its image caps the localisation window. `start_image` unknown
  // (nullopt): the first step searches the whole map (Localizer). `prepared`: the map's
  // features and place index (prepareLocalization), shared between runs; computed here
  // when null.
  TopologicalGoalSource(const TopoMap& map, const perception::SegmentMatcher& matcher, int goal_node,
                        const TopologicalGoalConfig& config = {}, std::optional<int> start_image = std::nullopt,
                        const MapLocalizationData* prepared = nullptr);

  // One step: `segments` are the query view's segments (perception not included).
  GoalMask step(const Observation& obs, const perception::Segments& segments);
  // `query`: the matcher's features of `obs`, when the caller has them already.
  GoalMask step(const Observation& obs, std::shared_ptr<const perception::FrameFeatures> query,
                const perception::Segments& segments);
  GoalMask step(std::shared_ptr<const perception::FrameFeatures> query, const perception::Segments& segments);
  const LocalizeResult& lastLocalization() const { return last_; }
  const GlobalPlanner& planner() const { return planner_; }
  const Localizer& localizer() const { return localizer_; }

 private:
  const perception::SegmentMatcher* matcher_;
  GlobalPlanner planner_;
  Localizer localizer_;
  LocalizeResult last_;
};

}  // namespace tango::topomap
