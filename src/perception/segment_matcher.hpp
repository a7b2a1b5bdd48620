#pragma once
// Segment correspondences between two images. Features of a frame are extracted once
// (map images are matched against many query frames) and are back-end specific.
#include <memory>
#include <utility>
#include <vector>

#include "core/observation.hpp"
#include "perception/segments.hpp"

namespace tango::perception {

struct PerceptionConfig;
struct PerceptionContext;

// Opaque per-frame features (keypoints + descriptors, instance ids, ...).
class FrameFeatures {
 public:
  virtual ~FrameFeatures() = default;
  // The frame's local descriptors, one row per keypoint (CV_32F, or CV_8U for binary
  // ones), for place recognition (perception/place_describer.hpp); nullptr when the
  // back-end has none (gt). May have zero rows.
  virtual const cv::Mat* localDescriptors() const { return nullptr; }
};

struct SegmentMatch {
  int source = -1;   // segment index in the source frame
  int target = -1;   // segment index in the target frame
  double score = 0;  // votes (shared keypoint matches), area-weighted when match_area
  int votes = 0;     // shared keypoint matches (1 for gt)
};

class SegmentMatcher {
 public:
  virtual ~SegmentMatcher() = default;
  virtual std::shared_ptr<const FrameFeatures> extract(const Observation& obs, const Segments& segments) const = 0;
  // At most one target per source segment (docs/reference.md §6.2). `match_area` (mapping) weights
  // votes by the area ratio and requires it > 0.5.
  virtual std::vector<SegmentMatch> match(const FrameFeatures& source, const Segments& source_segments,
                                          const FrameFeatures& target, const Segments& target_segments,
                                          bool match_area) const = 0;
};

std::unique_ptr<SegmentMatcher> makeSegmentMatcher(const PerceptionConfig& config, const PerceptionContext& context);

// A pixel correspondence: (x = col, y = row) in source and target images.
struct PixelMatch {
  Vec2f source;
  Vec2f target;
};

// docs/reference.md §6.2: votes pixel matches into segment matches. A keypoint votes for every
// segment containing it (masks may overlap; coordinates truncated to int); each source
// segment with >= 1 vote takes its best target (first on ties); with match_area the
// votes are weighted by min(a_i/a_j, a_j/a_i) and that ratio must exceed
// `min_area_ratio`.
std::vector<SegmentMatch> voteSegmentMatches(const std::vector<PixelMatch>& pixel_matches, const Segments& source,
                                             const Segments& target, bool match_area, double min_area_ratio = 0.5);

}  // namespace tango::perception
