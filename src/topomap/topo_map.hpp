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

struct TopoMap {
  MapMetadata meta;
  std::vector<cv::Mat> images;                  // teach RGB (CV_8UC3), one per image; may be empty
  std::vector<perception::Segments> segments;   // per teach image, area-descending
  ObjectGraph graph;                            // nodes = segments, in image order

  int imageCount() const { return static_cast<int>(segments.size()); }
  // Approximate heap + object footprint in bytes (images, masks, graph).
  std::size_t memoryBytes() const;
  // tango::Error unless graph nodes mirror the segments one to one (image, index, area,
  // bbox, instance id), images, when present, match the segments' size and goal_node
  // is a node of the graph.
  void validate() const;
};

// Graph nodes for the segments of each image, in order.
std::vector<MapNode> nodesFromSegments(const std::vector<perception::Segments>& segments);

}  // namespace tango::topomap
