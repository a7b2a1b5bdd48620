#include "topomap/map_builder.hpp"

#include "core/error.hpp"
#include "topomap/delaunay.hpp"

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
  map.segments.resize(n);
  std::vector<std::shared_ptr<const perception::FrameFeatures>> features(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Observation& obs = teach[i];
    validateObservation(obs, "map build");
    require(obs.rgb.cols == map.meta.camera.width && obs.rgb.rows == map.meta.camera.height,
            "map build: teach image {} is {}x{}, camera {}x{}", i, obs.rgb.cols, obs.rgb.rows,
            map.meta.camera.width, map.meta.camera.height);
    perception::Segments segs = segmenter.segment(obs);
    if (segs.empty()) {  // docs/reference.md §7.2: one all-true mask
      segs.width = obs.rgb.cols;
      segs.height = obs.rgb.rows;
      segs.items.push_back(perception::segmentFromMask(cv::Mat(obs.rgb.size(), CV_8UC1, cv::Scalar(255))));
    }
    perception::sortByAreaDescending(segs);
    features[i] = matcher.extract(obs, segs);
    map.segments[i] = std::move(segs);
    if (config.keep_images) map.images.push_back(obs.rgb.clone());
    if (progress) progress(i + 1, total);
  }
  std::vector<MapNode> nodes = nodesFromSegments(map.segments);
  std::vector<int> first(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) first[i + 1] = first[i] + static_cast<int>(map.segments[i].size());
  std::vector<MapEdge> edges;
  for (std::size_t i = 0; i < n; ++i) {
    auto intra = intraImageEdges(map.segments[i], first[i]);
    edges.insert(edges.end(), intra.begin(), intra.end());
    for (std::size_t j = i + 1; j <= std::min(n - 1, i + static_cast<std::size_t>(config.window)); ++j)
      for (const auto& m : matcher.match(*features[i], map.segments[i], *features[j], map.segments[j],
                                         config.match_area))
        edges.push_back({first[i] + m.source, first[j] + m.target, EdgeKind::kInter});
    if (progress) progress(n + i + 1, total);
  }
  map.graph = ObjectGraph(static_cast<int>(n), std::move(nodes), std::move(edges));
  return map;
}

}  // namespace tango::topomap
