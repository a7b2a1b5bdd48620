#include "topomap/map_builder.hpp"

#include <mutex>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "topomap/place_index.hpp"
#include "topomap/delaunay.hpp"
#include "topomap/sequence_bridges.hpp"

namespace tango::topomap {

void MapBuildConfig::validate(const ConfigKey& key) const {
  require(window >= 1 && window <= 1000, "{} = {}: expected 1..1000 images", key("window"), window);
}

std::vector<MapEdge> intraImageEdges(const perception::Segments& segments, int first_node) {
  std::vector<Vec2f> centroids;
  centroids.reserve(segments.size());
  for (const auto& s : segments.items) centroids.push_back(s.centroid);
  std::vector<MapEdge> edges;
  for (const auto& [a, b] : delaunayEdges(centroids)) edges.push_back({first_node + a, first_node + b, EdgeKind::kIntra});
  return edges;
}

TopoMap buildMap(const std::vector<Observation>& teach, const perception::Segmenter& segmenter,
                 const perception::SegmentMatcher& matcher, const MapBuildConfig& config, MapMetadata meta,
                 const BuildProgress& progress) {
  config.validate();
  require(!teach.empty(), "map build: the teach run has no images");
  const std::size_t n = teach.size();
  const std::size_t total = 2 * n;  // segmentation pass + matching pass
  TopoMap map;
  map.meta = std::move(meta);
  map.meta.window = config.window;
  for (std::size_t i = 0; i < n; ++i) {  // checked up front: the first bad frame is the one reported
    validateObservation(teach[i], "map build");
    require(teach[i].rgb.cols == map.meta.camera.width && teach[i].rgb.rows == map.meta.camera.height,
            "map build: teach image {} is {}x{}, camera {}x{}", i, teach[i].rgb.cols, teach[i].rgb.rows,
            map.meta.camera.width, map.meta.camera.height);
  }
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto tick = [&] {
    if (!progress) return;
    const std::lock_guard lock(progress_mutex);
    progress(++done, total);
  };
  // Images are independent until the matching pass, and pairs within it: both run in
  // parallel (back-ends are const and thread-safe); the results do not depend on the order.
  map.segments.resize(n);
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features(n);
  parallelFor(n, [&](std::size_t i) {
    const Observation& obs = teach[i];
    perception::Segments segs = segmenter.segment(obs);
    if (segs.empty()) {  // docs/reference.md §7.2: one all-true mask
      segs.width = obs.rgb.cols;
      segs.height = obs.rgb.rows;
      segs.items.push_back(perception::segmentFromMask(cv::Mat(obs.rgb.size(), CV_8UC1, cv::Scalar(255))));
    }
    perception::sortByAreaDescending(segs);
    features[i] = matcher.extract(obs, segs);
    map.segments[i] = std::move(segs);
    tick();
  });
  if (config.keep_images)
    for (const auto& obs : teach) map.images.push_back(obs.rgb.clone());
  std::vector<MapNode> nodes = nodesFromSegments(map.segments);
  const std::vector<int> first = firstNodeIds(map.segments);
  std::vector<std::vector<MapEdge>> edges_of(n);
  parallelFor(n, [&](std::size_t i) {
    std::vector<MapEdge>& edges = edges_of[i];
    edges = intraImageEdges(map.segments[i], first[i]);
    for (std::size_t j = i + 1; j <= std::min(n - 1, i + static_cast<std::size_t>(config.window)); ++j)
      for (const auto& m : matcher.match(*features[i], map.segments[i], *features[j], map.segments[j],
                                         config.match_area))
        edges.push_back({first[i] + m.source, first[j] + m.target, EdgeKind::kInter});
    tick();
  });
  std::vector<MapEdge> edges;
  for (auto& e : edges_of) edges.insert(edges.end(), e.begin(), e.end());
  if (config.bridge_gaps)
    for (const MapEdge& e : sequenceBridges(map.segments, edges)) edges.push_back(e);
  map.graph = ObjectGraph(static_cast<int>(n), std::move(nodes), std::move(edges));
  std::vector<cv::Mat> rgb;
  for (const auto& obs : teach) rgb.push_back(obs.rgb);
  map.places = describeMapPlaces(map, features, rgb);
  return map;
}

}  // namespace tango::topomap
