#include "topomap/topo_map.hpp"

#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::topomap {

std::vector<MapNode> nodesFromSegments(const std::vector<perception::Segments>& segments) {
  std::vector<MapNode> nodes;
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = 0; j < segments[i].size(); ++j) {
      const auto& s = segments[i].items[j];
      nodes.push_back({static_cast<int>(i), static_cast<int>(j), s.area, s.centroid, s.bbox, s.instance_id});
    }
  return nodes;
}

std::vector<int> firstNodeIds(const std::vector<perception::Segments>& segments) {
  std::vector<int> first(segments.size() + 1, 0);
  for (std::size_t i = 0; i < segments.size(); ++i) first[i + 1] = first[i] + static_cast<int>(segments[i].size());
  return first;
}

std::size_t TopoMap::memoryBytes() const {
  std::size_t bytes = sizeof(*this) + graph.memoryBytes();
  for (const auto& im : images) bytes += im.total() * im.elemSize() + sizeof(cv::Mat);
  for (const auto& segs : segments) {
    bytes += sizeof(segs);
    for (const auto& s : segs.items)
      bytes += sizeof(s) + s.mask.total() * s.mask.elemSize() + s.descriptor.capacity() * sizeof(float);
  }
  bytes += places.descriptors.total() * places.descriptors.elemSize();
  bytes += places.vocabulary.total() * places.vocabulary.elemSize();
  return bytes;
}

void TopoMap::validate() const {
  require(graph.imageCount() == imageCount(), "map: graph has {} images, segments {}", graph.imageCount(),
          imageCount());
  require(images.empty() || images.size() == segments.size(), "map: {} teach images for {} segment sets",
          images.size(), segments.size());
  require(!meta.goal_node || (*meta.goal_node >= 0 && *meta.goal_node < graph.nodeCount()),
          "map: goal node {} outside 0..{}", meta.goal_node.value_or(-1), graph.nodeCount() - 1);
  if (!places.empty()) {
    require(places.kind != perception::PlaceBackend::kNone, "map: place descriptors of kind none: expected vlad or dnn");
    require(places.descriptors.type() == CV_32FC1 && places.descriptors.rows == imageCount(),
            "map: {} place descriptor rows for {} images: expected one CV_32F row per image", places.descriptors.rows,
            imageCount());
    require(cv::checkRange(places.descriptors), "map: place descriptors have non-finite values");
    require(places.kind != perception::PlaceBackend::kVlad || (places.vocabulary.type() == CV_32FC1 && !places.vocabulary.empty() &&
                                      places.descriptors.cols == places.vocabulary.rows * places.vocabulary.cols),
            "map: vlad place descriptors of {} values need a words x D vocabulary with words·D = {}",
            places.descriptors.cols, places.descriptors.cols);
  }
  int node = 0;
  for (int i = 0; i < imageCount(); ++i) {
    const auto& segs = segments[i];
    segs.validate();
    require(segs.width == meta.camera.width && segs.height == meta.camera.height,
            "map: image {} segments are {}x{}, camera {}x{}", i, segs.width, segs.height, meta.camera.width,
            meta.camera.height);
    if (!images.empty())
      require(images[i].type() == CV_8UC3 && images[i].cols == segs.width && images[i].rows == segs.height,
              "map: teach image {} is not a {}x{} RGB image", i, segs.width, segs.height);
    require(graph.nodeCountOf(i) == static_cast<int>(segs.size()), "map: image {} has {} segments but {} nodes", i,
            segs.size(), graph.nodeCountOf(i));
    for (std::size_t j = 0; j < segs.size(); ++j, ++node) {
      const MapNode& nd = graph.node(node);
      const auto& s = segs.items[j];
      require(nd.area == s.area && nd.bbox == s.bbox && nd.instance_id == s.instance_id,
              "map: node {} disagrees with segment {} of image {}", node, j, i);
    }
  }
}

}  // namespace tango::topomap
