#pragma once
// A built topological map: the teach images, their segments and the object graph over
// them, plus what was used to build it. map_io.hpp stores it on disk.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "perception/perception_config.hpp"
#include "perception/segments.hpp"
#include "topomap/object_graph.hpp"

namespace tango::topomap {

struct MapMetadata {
  CameraConfig camera;                          // camera of the teach run
  perception::PerceptionConfig perception;      // back-ends that segmented and matched
  int window = 3;                               // inter-image matching window (docs/reference.md §7.4)
  std::optional<std::uint32_t> goal_instance_id;  // the episode's goal object, if known
  std::optional<int> goal_node;                 // its node in the last teach image (docs/reference.md §9.1), if found
  std::string source;                           // e.g. the episode folder
};

// Place recognition descriptors of the map images (topomap/place_index.hpp; map format
// version 2). Empty when the map was built without (perception.place = none, gt matcher)
// or read from a version-1 map: the localiser then computes them from the map images.
struct PlaceData {
  perception::PlaceBackend kind = perception::PlaceBackend::kNone;  // perception.place that made them
  cv::Mat vocabulary;    // vlad: words x D CV_32F (trained on this map's images); else empty
  cv::Mat descriptors;   // image_count x dims CV_32F, one unit (or zero) row per image; empty = none
  bool empty() const { return descriptors.empty(); }
};

struct TopoMap {
  MapMetadata meta;
  std::vector<cv::Mat> images;                  // teach RGB (CV_8UC3), one per image; may be empty
  std::vector<perception::Segments> segments;   // per teach image, area-descending
  ObjectGraph graph;                            // nodes = segments, in image order
  PlaceData places;                             // per-image place descriptors (may be empty)

  int imageCount() const { return static_cast<int>(segments.size()); }
  // Approximate heap + object footprint in bytes (images, masks, graph).
  std::size_t memoryBytes() const;
  // tango::Error unless graph nodes mirror the segments one to one (image, index, area,
  // bbox, instance id), images, when present, match the segments' size, goal_node
  // is a node of the graph and place descriptors, when present, have one finite row per image.
  void validate() const;
};

// Graph nodes for the segments of each image, in order.
std::vector<MapNode> nodesFromSegments(const std::vector<perception::Segments>& segments);
// Node id of each image's first segment, one entry per image plus the node count: node
// (image i, segment s) = first[i] + s.
std::vector<int> firstNodeIds(const std::vector<perception::Segments>& segments);

}  // namespace tango::topomap
