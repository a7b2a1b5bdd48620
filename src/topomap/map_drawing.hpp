#pragma once
// A picture of a map for people: teach images tiled in a grid, each node a dot at its
// centroid, intra-image edges in white, inter-image edges in yellow across tiles (sequence
// edges across a gap of the teach run in magenta), the goal node ringed in red.
#include <opencv2/core/mat.hpp>

#include "core/config_key.hpp"
#include "topomap/topo_map.hpp"

namespace tango::topomap {

struct MapDrawConfig {
  int columns = 8;          // tiles per row
  double scale = 0.5;       // tile size relative to the teach image
  int first_image = 0;      // first teach image drawn
  int max_images = 64;      // at most this many images
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("columns", columns, "tiles per row");
    v("scale", scale, "tile size relative to the teach image");
    v("first_image", first_image, "first teach image drawn");
    v("max_images", max_images, "most images drawn");
  }
};

// CV_8UC3 RGB. Maps without stored images are drawn on grey tiles with segment outlines.
cv::Mat drawMap(const TopoMap& map, const MapDrawConfig& config = {});

}  // namespace tango::topomap
