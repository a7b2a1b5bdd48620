#include "sim/top_down_map.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::sim {
namespace {

using Rgb = cv::Vec3b;

const cv::Scalar kPathColor(30, 90, 255);
const cv::Scalar kStartColor(0, 170, 0);
const cv::Scalar kEasyColor(255, 140, 0);
const cv::Scalar kHardColor(230, 200, 0);
const cv::Scalar kGoalColor(220, 0, 0);
const cv::Scalar kAltGoalColor(200, 0, 200);

bool inList(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// A saturated colour per instance id (golden-ratio hue steps), stable across runs.
Rgb instanceColor(std::uint32_t id) {
  const double hue = std::fmod(id * 0.61803398875, 1.0) * 6.0;
  const int i = static_cast<int>(hue);
  const double f = hue - i;
  const auto v = [](double x) { return static_cast<std::uint8_t>(std::lround(40 + 200 * x)); };
  switch (i % 6) {
    case 0: return {v(1), v(f), v(0)};
    case 1: return {v(1 - f), v(1), v(0)};
    case 2: return {v(0), v(1), v(f)};
    case 3: return {v(0), v(1 - f), v(1)};
    case 4: return {v(f), v(0), v(1)};
    default: return {v(1), v(0), v(1 - f)};
  }
}

Rgb blend(const Rgb& a, const Rgb& b, double t) {
  Rgb out;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(a[k] * (1 - t) + b[k] * t));
  return out;
}

}  // namespace

void TopDownOptions::validate(const ConfigKey& key) const {
  require(std::isfinite(metres_per_pixel) && metres_per_pixel >= 0.001 && metres_per_pixel <= 10.0,
          "{} = {}: expected in [0.001, 10]", key("metres_per_pixel"), metres_per_pixel);
  require(std::isfinite(margin_m) && margin_m >= 0.0 && margin_m <= 100.0, "{} = {}: expected in [0, 100]",
          key("margin_m"), margin_m);
  require(std::isfinite(max_height_m), "{} = {}: expected finite", key("max_height_m"), max_height_m);
}

TopDownFrame TopDownFrame::around(const Eigen::AlignedBox3f& box, double margin_m, double metres_per_pixel) {
  require(!box.isEmpty() && box.min().allFinite() && box.max().allFinite(), "top-down view: empty or non-finite scene box");
  require(std::isfinite(metres_per_pixel) && metres_per_pixel > 0, "top-down view: metres_per_pixel = {}: expected > 0",
          metres_per_pixel);
  TopDownFrame f;
  f.metres_per_pixel = metres_per_pixel;
  f.x_min = box.min().x() - margin_m;
  f.z_min = box.min().z() - margin_m;
  // 1e-3 pixel: float box corners must not add a column of rounding noise.
  const double w = std::ceil((box.max().x() + margin_m - f.x_min) / metres_per_pixel - 1e-3);
  const double h = std::ceil((box.max().z() + margin_m - f.z_min) / metres_per_pixel - 1e-3);
  require(w >= 1 && h >= 1 && w <= 8192 && h <= 8192,
          "top-down view: {}x{} pixels at {} m/pixel: expected at most 8192 a side (use a coarser scale)", w, h,
          metres_per_pixel);
  f.width = static_cast<int>(w);
  f.height = static_cast<int>(h);
  return f;
}

cv::Point TopDownFrame::toPixel(const Vec3d& p) const {
  return {static_cast<int>(std::floor((p.x() - x_min) / metres_per_pixel)),
          static_cast<int>(std::floor((p.z() - z_min) / metres_per_pixel))};
}

cv::Mat composeTopDown(const Scene& scene, const cv::Mat& rgb, const cv::Mat& instances, const cv::Mat& navigable) {
  require(rgb.type() == CV_8UC3 && instances.type() == CV_32SC1 && navigable.type() == CV_8UC1,
          "top-down layers: types {}/{}/{}: expected CV_8UC3 rgb, CV_32SC1 instances, CV_8UC1 navigability", rgb.type(),
          instances.type(), navigable.type());
  require(rgb.size() == instances.size() && rgb.size() == navigable.size(),
          "top-down layers: sizes {}x{} / {}x{} / {}x{}: expected equal", rgb.cols, rgb.rows, instances.cols,
          instances.rows, navigable.cols, navigable.rows);
  cv::Mat out(rgb.size(), CV_8UC3);
  const Rgb kNavigable(90, 200, 90), kWall(70, 70, 70), kFloor(215, 215, 215);
  for (int r = 0; r < rgb.rows; ++r)
    for (int c = 0; c < rgb.cols; ++c) {
      Rgb px = rgb.at<Rgb>(r, c);
      const int id = instances.at<int>(r, c);
      if (id == 0) {
        px = Rgb(255, 255, 255);
      } else if (const Instance* inst = scene.instance(static_cast<std::uint32_t>(id))) {
        if (inst->category == "wall") px = kWall;
        else if (inList(traversableCategories(), inst->category)) px = blend(px, kFloor, 0.6);
        else px = blend(px, instanceColor(inst->id), 0.6);
      }
      if (navigable.at<std::uint8_t>(r, c) == 255) px = blend(px, kNavigable, 0.5);
      out.at<Rgb>(r, c) = px;
    }
  return out;
}

void drawEpisodeOverlay(cv::Mat& image, const TopDownFrame& frame, const Episode& episode) {
  require(image.type() == CV_8UC3, "episode overlay: image type {}: expected CV_8UC3", image.type());
  const double mpp = frame.metres_per_pixel;
  const int thick = std::max(1, static_cast<int>(std::lround(0.04 / mpp)));
  const int radius = std::max(3, static_cast<int>(std::lround(0.15 / mpp)));
  std::vector<cv::Point> path;
  for (const auto& p : episode.teach_poses) path.push_back(frame.toPixel(p.position));
  cv::polylines(image, path, false, kPathColor, thick, cv::LINE_AA);
  const Vec3d c = episode.goal_object_center;
  cv::circle(image, frame.toPixel(c), radius / 2 + 1, kGoalColor, thick, cv::LINE_AA);
  auto marker = [&](const Pose& pose, const cv::Scalar& color) {
    const cv::Point at = frame.toPixel(pose.position);
    cv::circle(image, at, radius, color, cv::FILLED, cv::LINE_AA);
    cv::line(image, at, frame.toPixel(pose.position + pose.forward() * (2.5 * radius * mpp)), color, thick,
             cv::LINE_AA);
  };
  marker(episode.startPose(Difficulty::kFull), kStartColor);
  marker(episode.startPose(Difficulty::kHard), kHardColor);
  marker(episode.startPose(Difficulty::kEasy), kEasyColor);
  marker(episode.teach_poses.back(), kGoalColor);
  if (episode.alt_goal) cv::circle(image, frame.toPixel(episode.alt_goal->position), radius, kAltGoalColor, thick);
}

std::vector<LegendItem> episodeOverlayLegend(bool alt_goal) {
  using Mark = LegendItem::Mark;
  std::vector<LegendItem> items{{"teach path", kPathColor, Mark::kLine},
                                {"start: full (teach start)", kStartColor, Mark::kDot},
                                {"hard (~5 m)", kHardColor, Mark::kDot},
                                {"easy (~3 m)", kEasyColor, Mark::kDot},
                                {"goal (last teach pose)", kGoalColor, Mark::kDot}};
  if (alt_goal) items.push_back({"alt goal", kAltGoalColor, Mark::kRing});
  return items;
}

cv::Mat drawTopDownMap(const Scene& scene, const NavMesh& navmesh, const Renderer& renderer, const Episode* episode,
                       const TopDownOptions& options) {
  options.validate();
  const TopDownFrame f = TopDownFrame::around(scene.bounds(), options.margin_m, options.metres_per_pixel);
  const Observation top = renderer.renderTopDown(f.x_min, f.z_min, f.xMax(), f.zMax(), f.metres_per_pixel,
                                                 options.max_height_m);
  double floor_y = scene.bounds().min().y();
  if (episode) {
    floor_y = 0.0;
    for (const auto& p : episode->teach_poses) floor_y += p.position.y() / episode->teach_poses.size();
  }
  cv::Mat nav = navmesh.topDownGrid(f.x_min, f.z_min, f.xMax(), f.zMax(), f.metres_per_pixel, floor_y);
  // Both layers should already be width × height; resample defensively if a back-end rounds differently.
  cv::Mat rgb = top.rgb, ids = top.instances;
  const cv::Size size(f.width, f.height);
  if (rgb.size() != size) cv::resize(rgb, rgb, size, 0, 0, cv::INTER_NEAREST);
  if (ids.size() != size) cv::resize(ids, ids, size, 0, 0, cv::INTER_NEAREST);
  if (nav.size() != size) cv::resize(nav, nav, size, 0, 0, cv::INTER_NEAREST);
  cv::Mat image = composeTopDown(scene, rgb, ids, nav);
  if (episode) drawEpisodeOverlay(image, f, *episode);
  return image;
}

}  // namespace tango::sim
