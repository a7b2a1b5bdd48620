#pragma once
// Localisation against the map (docs/reference.md §8): match the query's segments to the map images
// in a temporal window around the previous estimate; the estimate is the most common
// image among the matched nodes of the last `history_size` steps. Lost steps widen the
// window (relocalisation); when still lost the previous estimate is kept and reported.
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/config_key.hpp"
#include "perception/segment_matcher.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct LocalizerConfig {
  int loc_radius = 4;       // window diameter = 2·loc_radius images (docs/reference.md §8.1)
  int reloc_rad_add = 2;    // each relocalisation grows the radius by this
  int reloc_rad_max = 15;   // ... up to this radius
  int subsample_ref = 1;    // stride over the window's images
  int min_num_matches = 0;  // lost ⇔ matched pairs <= this
  int history_size = 8;     // steps of matched nodes in the mode vote
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("loc_radius", loc_radius, "localisation window radius, images");
    v("reloc_rad_add", reloc_rad_add, "radius added per relocalisation attempt, images");
    v("reloc_rad_max", reloc_rad_max, "largest relocalisation radius, images");
    v("subsample_ref", subsample_ref, "stride over the window's images");
    v("min_num_matches", min_num_matches, "lost when matched pairs <= this");
    v("history_size", history_size, "steps of matched nodes voting for the image");
  }
};

// A query segment associated with a map node.
struct NodeMatch {
  int query_segment = -1;
  int node = -1;
};

enum class LocalizeStatus {
  kLocalized,    // matched in the first window
  kRelocalized,  // matched after widening the window
  kLost,         // no match anywhere searched: previous estimate kept
  kNoSegments,   // the query had no segments: previous estimate kept
};

struct LocalizeResult {
  LocalizeStatus status = LocalizeStatus::kLost;
  int image = 0;                   // estimated teach image
  std::vector<NodeMatch> matches;  // this step's associations (empty when lost)
  int window_begin = 0, window_end = 0;  // last searched images [begin, end)
  bool lost() const { return status == LocalizeStatus::kLost || status == LocalizeStatus::kNoSegments; }
};

// Features of every map image for `matcher` (extracted once per map and matcher).
std::vector<std::shared_ptr<const perception::FrameFeatures>> extractMapFeatures(
    const TopoMap& map, const perception::SegmentMatcher& matcher);

class Localizer {
 public:
  // Keeps references to map and matcher. `goal_image` caps the window (docs/reference.md §8.1);
  // `start_image` (the start pose's nearest teach image) seeds the first window, else
  // the first successful step searches the whole map up to the goal.
  Localizer(const TopoMap& map, const perception::SegmentMatcher& matcher,
            std::vector<std::shared_ptr<const perception::FrameFeatures>> map_features, int goal_image,
            const LocalizerConfig& config = {}, std::optional<int> start_image = std::nullopt);

  LocalizeResult localize(const Observation& query, const perception::Segments& segments);
  LocalizeResult localize(const perception::FrameFeatures& query, const perception::Segments& segments);
  int estimate() const { return estimate_; }

 private:
  // Matches the query with images [begin, end) not yet searched this step.
  void matchWindow(const perception::FrameFeatures& query, const perception::Segments& segments, int begin, int end,
                   std::vector<NodeMatch>& out);

  const TopoMap* map_;
  const perception::SegmentMatcher* matcher_;
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features_;
  int goal_image_;
  LocalizerConfig config_;
  int estimate_ = 0;
  bool search_all_ = false;
  std::deque<std::vector<int>> history_;  // matched node ids per step
  std::vector<int> votes_;                // per image, reused
  std::vector<char> searched_;            // per image, reused
};

}  // namespace tango::topomap
