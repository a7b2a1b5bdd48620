#include "topomap/map_drawing.hpp"

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::topomap {

void MapDrawConfig::validate(const ConfigKey& key) const {
  require(columns >= 1 && columns <= 100, "{} = {}: expected 1..100", key("columns"), columns);
  require(scale > 0.05 && scale <= 4.0, "{} = {}: expected (0.05, 4]", key("scale"), scale);
  require(first_image >= 0, "{} = {}: expected >= 0", key("first_image"), first_image);
  require(max_images >= 1 && max_images <= 1000, "{} = {}: expected 1..1000", key("max_images"), max_images);
}

cv::Mat drawMap(const TopoMap& map, const MapDrawConfig& config) {
  config.validate();
  require(config.first_image < map.imageCount(), "map show: first image {} but the map has {} images",
          config.first_image, map.imageCount());
  const int count = std::min(config.max_images, map.imageCount() - config.first_image);
  const int tw = std::max(1, static_cast<int>(map.meta.camera.width * config.scale));
  const int th = std::max(1, static_cast<int>(map.meta.camera.height * config.scale));
  const int cols = std::min(config.columns, count), rows = (count + cols - 1) / cols;
  const int pad = 4;
  cv::Mat canvas(rows * (th + pad) + pad, cols * (tw + pad) + pad, CV_8UC3, cv::Scalar(30, 30, 30));
  auto origin = [&](int image) {
    const int k = image - config.first_image;
    return cv::Point(pad + (k % cols) * (tw + pad), pad + (k / cols) * (th + pad));
  };
  auto inView = [&](int image) { return image >= config.first_image && image < config.first_image + count; };
  auto pointOf = [&](int node) {
    const MapNode& n = map.graph.node(node);
    return origin(n.image) + cv::Point(static_cast<int>(n.centroid.x() * config.scale),
                                       static_cast<int>(n.centroid.y() * config.scale));
  };
  for (int i = config.first_image; i < config.first_image + count; ++i) {
    cv::Mat tile = canvas(cv::Rect(origin(i), cv::Size(tw, th)));
    if (!map.images.empty()) {
      cv::resize(map.images[i], tile, tile.size(), 0, 0, cv::INTER_AREA);
      tile *= 0.6;  // dim so the graph stands out
    } else {
      tile.setTo(cv::Scalar(70, 70, 70));
      cv::Mat labels;
      cv::resize(map.segments[i].labelImage(), labels, tile.size(), 0, 0, cv::INTER_NEAREST);
      for (int r = 1; r < th; ++r)
        for (int c = 1; c < tw; ++c)
          if (labels.at<int>(r, c) != labels.at<int>(r - 1, c) || labels.at<int>(r, c) != labels.at<int>(r, c - 1))
            tile.at<cv::Vec3b>(r, c) = cv::Vec3b(150, 150, 150);
    }
    cv::putText(tile, std::to_string(i), cv::Point(3, 12), cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(255, 255, 255));
  }
  // Inter edges first, half-transparent (they are many), intra edges on top.
  cv::Mat overlay = canvas.clone();
  for (const MapEdge& e : map.graph.edges()) {
    const int ia = map.graph.node(e.a).image, ib = map.graph.node(e.b).image;
    if (e.kind != EdgeKind::kIntra && inView(ia) && inView(ib))
      cv::line(overlay, pointOf(e.a), pointOf(e.b),
               e.kind == EdgeKind::kInter ? cv::Scalar(255, 220, 0) : cv::Scalar(255, 0, 255), 1, cv::LINE_AA);
  }
  cv::addWeighted(overlay, 0.5, canvas, 0.5, 0.0, canvas);
  for (const MapEdge& e : map.graph.edges())
    if (e.kind == EdgeKind::kIntra && inView(map.graph.node(e.a).image))
      cv::line(canvas, pointOf(e.a), pointOf(e.b), cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  for (int n = 0; n < map.graph.nodeCount(); ++n)
    if (inView(map.graph.node(n).image)) cv::circle(canvas, pointOf(n), 2, cv::Scalar(0, 200, 255), cv::FILLED);
  if (map.meta.goal_node && inView(map.graph.node(*map.meta.goal_node).image))
    cv::circle(canvas, pointOf(*map.meta.goal_node), 6, cv::Scalar(255, 0, 0), 2, cv::LINE_AA);
  return canvas;
}

}  // namespace tango::topomap
