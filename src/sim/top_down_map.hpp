#pragma once
// Top-down pictures of a scene for people (`tango scene show`): the orthographic render,
// instances tinted by id, the navigable area shaded, and optionally an episode's teach path
// with its start (full), easy/hard starts, goal and alt goal marked.
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

#include "core/config_key.hpp"
#include "core/geometry.hpp"
#include "sim/episode.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

struct TopDownOptions {
  double metres_per_pixel = 0.03;  // image scale
  double margin_m = 0.5;           // border around the scene bounds
  double max_height_m = 2.0;       // geometry above this is cut (ceilings)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("metres_per_pixel", metres_per_pixel, "image scale, metres per pixel");
    v("margin_m", margin_m, "border around the scene, metres");
    v("max_height_m", max_height_m, "cut geometry above this height, metres");
  }
};

// World box ↔ image: rows = +z, cols = +x, pixel (r, c) covers
// [x_min + c·mpp, x_min + (c+1)·mpp) × [z_min + r·mpp, z_min + (r+1)·mpp).
struct TopDownFrame {
  double x_min = 0, z_min = 0, metres_per_pixel = 0.05;
  int width = 0, height = 0;
  double xMax() const { return x_min + width * metres_per_pixel; }
  double zMax() const { return z_min + height * metres_per_pixel; }
  // The frame around `box` (xz) with `margin_m` on every side; tango::Error if the box is
  // empty or the image would exceed 8192 pixels a side.
  static TopDownFrame around(const Eigen::AlignedBox3f& box, double margin_m, double metres_per_pixel);
  cv::Point toPixel(const Vec3d& p) const;  // pixel containing p (may lie outside the image)
};

// Colour picture (CV_8UC3, RGB) from the layers of one frame: `rgb` (CV_8UC3) and `instances`
// (CV_32SC1) of Renderer::renderTopDown, `navigable` (CV_8UC1, 255 = navigable) of
// NavMesh::topDownGrid, all of the same size. tango::Error on mismatched layers.
cv::Mat composeTopDown(const Scene& scene, const cv::Mat& rgb, const cv::Mat& instances, const cv::Mat& navigable);

// Draws the teach path and the markers of `episode` onto `image` (RGB) in `frame`.
void drawEpisodeOverlay(cv::Mat& image, const TopDownFrame& frame, const Episode& episode);

// One entry of the legend of what drawEpisodeOverlay draws (colours RGB, as the image).
struct LegendItem {
  enum class Mark { kLine, kDot, kRing };
  std::string label;
  cv::Scalar rgb;
  Mark mark = Mark::kLine;
};
// The overlay's legend: teach path, the three start markers, the goal and (with
// `alt_goal`) the alternative goal, in that order.
std::vector<LegendItem> episodeOverlayLegend(bool alt_goal);

// The whole picture: frame around the scene, layers rendered and composed, episode drawn if given.
cv::Mat drawTopDownMap(const Scene& scene, const NavMesh& navmesh, const Renderer& renderer, const Episode* episode,
                       const TopDownOptions& options = {});

}  // namespace tango::sim
