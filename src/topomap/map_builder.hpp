#pragma once
// Builds the object-level topological map from a teach run (docs/reference.md §7): segment every
// image, Delaunay intra-image edges, correspondences with the next `window` images as
// inter-image edges, and sequence edges across the gaps nothing matched across (bridge_gaps;
// off is the reference). Works with any Segmenter / SegmentMatcher back-end.
#include <functional>
#include <vector>

#include "core/config_key.hpp"
#include "core/observation.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct MapBuildConfig {
  int window = 3;           // each image is matched with the next `window` images (docs/reference.md §7.4)
  bool match_area = true;   // area-ratio test while mapping (docs/reference.md §6.2, mapping uses True)
  bool keep_images = true;  // store the teach RGB in the map (needed by `map show`, non-gt matchers)
  bool bridge_gaps = true;  // join consecutive images that no correspondence joins (sequence_bridges.hpp)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("window", window, "inter-image matching window, images");
    v("match_area", match_area, "area-weighted segment matching while mapping");
    v("keep_images", keep_images, "store the teach images in the map");
    v("bridge_gaps", bridge_gaps, "join consecutive teach images that no correspondence joins, by segment overlap");
  }
};

// Called after each image is processed: (done, total) over segmentation + matching.
using BuildProgress = std::function<void(std::size_t done, std::size_t total)>;

// `meta` is copied into the map (camera must match the frames). An image without any
// segment gets one whole-image segment, as the reference does (docs/reference.md §7.2).
// tango::Error on an empty run, frames of different sizes or malformed frames.
TopoMap buildMap(const std::vector<Observation>& teach, const perception::Segmenter& segmenter,
                 const perception::SegmentMatcher& matcher, const MapBuildConfig& config, MapMetadata meta,
                 const BuildProgress& progress = {});

// Intra-image edges of one image's segments (Delaunay over centroids), as node ids
// offset by `first_node`.
std::vector<MapEdge> intraImageEdges(const perception::Segments& segments, int first_node);

}  // namespace tango::topomap
