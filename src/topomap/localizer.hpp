#pragma once
// Localisation against the map (docs/reference.md §8): match the query's segments to the map images in
// a temporal window around the previous estimate; a temporal filter over the teach index
// (index_filter.hpp: a discrete Bayes filter with a forward-motion prior, or the
// reference's mode vote over `history_size` steps) turns the matches into the estimate.
// With place recognition (place_index.hpp), an unknown start ranks the whole map and
// verifies the best candidates by segment matching, and a lost window search runs the same
// global search before the window widens (relocalisation). When still lost, the view is
// tracked: matched against the previous view, whose segments' map nodes it inherits
// (track_steps); failing that the previous estimate is kept and reported lost.
#include <memory>
#include <optional>
#include <vector>

#include "core/config_key.hpp"
#include "perception/segment_matcher.hpp"
#include "topomap/index_filter.hpp"
#include "topomap/localizer_config.hpp"
#include "topomap/place_index.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

// A query segment associated with a map node.
struct NodeMatch {
  int query_segment = -1;
  int node = -1;
  int votes = 1;  // shared keypoint matches behind it (1 for gt perception)
};

enum class LocalizeStatus {
  kLocalized,    // matched in the first window (or, first step, by the start search)
  kRelocalized,  // matched after a place-recognition search or widening the window
  kTracked,      // no map match; segments inherit the nodes of the previous view's segments
  kLost,         // no match anywhere searched: previous estimate kept
  kNoSegments,   // the query had no segments: previous estimate kept
};

struct LocalizeResult {
  LocalizeStatus status = LocalizeStatus::kLost;
  int image = 0;                   // estimated teach image
  double confidence = 0.0;         // estimateConfidence of the filter after this step, in [0, 1]
  std::vector<NodeMatch> matches;  // this step's associations (empty when lost; inherited when tracked)
  int window_begin = 0, window_end = 0;  // last searched window [begin, end)
  bool place_search = false;       // place recognition ranked the map this step
  bool lost() const { return status == LocalizeStatus::kLost || status == LocalizeStatus::kNoSegments; }
};

// Features of every map image for `matcher` (extracted once per map and matcher).
std::vector<std::shared_ptr<const perception::FrameFeatures>> extractMapFeatures(
    const TopoMap& map, const perception::SegmentMatcher& matcher);

// Everything localisation precomputes for one map and matcher: the features of every map
// image and the place index (nullptr without place recognition). Prepare it once per map
// and share it between runs.
struct MapLocalizationData {
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features;
  std::shared_ptr<const PlaceIndex> places;
};
MapLocalizationData prepareLocalization(const TopoMap& map, const perception::SegmentMatcher& matcher);

class Localizer {
 public:
  // Keeps references to map and matcher. `goal_image` caps the window (docs/reference.md §8.1);
  // `start_image` (the start pose's nearest teach image) seeds the first window, else the
  // first step searches the whole map: by place recognition when `places` is given
  // (makePlaceIndex), else by matching every image up to the goal.
  Localizer(const TopoMap& map, const perception::SegmentMatcher& matcher,
            std::vector<std::shared_ptr<const perception::FrameFeatures>> map_features, int goal_image,
            const LocalizerConfig& config = {}, std::optional<int> start_image = std::nullopt,
            std::shared_ptr<const PlaceIndex> places = nullptr);

  LocalizeResult localize(const Observation& query, const perception::Segments& segments);
  // `query` are the matcher's features of `obs`; the dnn place descriptor also needs obs.rgb.
  // Kept for the next step's tracking.
  LocalizeResult localize(const Observation& obs, std::shared_ptr<const perception::FrameFeatures> query,
                          const perception::Segments& segments);
  // Without the frame: place recognition only by back-ends that work on features (vlad).
  LocalizeResult localize(std::shared_ptr<const perception::FrameFeatures> query, const perception::Segments& segments);
  int estimate() const { return filter_->estimate(); }
  // Probability of each image up to the goal image (bayes) or the normalised votes (vote).
  std::vector<double> belief() const { return filter_->belief(); }

 private:
  struct Search;
  // localize() but its confidence: matches the view with the map and steps the filter.
  LocalizeResult matchAndFilter(const Observation& obs, std::shared_ptr<const perception::FrameFeatures> features,
                                const perception::Segments& segments);
  // The last view with map nodes: matched to the map, or tracked from such a view.
  struct Track {
    std::shared_ptr<const perception::FrameFeatures> features;
    perception::Segments segments;
    std::vector<NodeMatch> matches;  // its segments' map nodes
    int age = 0;                     // steps since the map matched
  };
  // Matches the query with images [begin, end) not yet searched this step.
  void matchWindow(Search& s, int begin, int end);
  // Place recognition: verifies the best candidates not yet searched; true if one verified.
  bool placeSearch(Search& s, LocalizeResult& result);
  void windowSearch(Search& s, LocalizeResult& result);
  // Inherits nodes from the track's view; true if a segment did.
  bool trackSearch(const Search& s, LocalizeResult& result);

  const TopoMap* map_;
  const perception::SegmentMatcher* matcher_;
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features_;
  int goal_image_;
  LocalizerConfig config_;
  std::shared_ptr<const PlaceIndex> places_;
  std::unique_ptr<IndexFilter> filter_;
  bool started_ = false;                 // a step has matched since the (unknown) start
  bool first_step_ = true;
  std::optional<Track> track_;
  std::vector<int> counts_;              // per image: query segments matched this step, reused
  std::vector<char> searched_;           // per image, reused
};

}  // namespace tango::topomap
