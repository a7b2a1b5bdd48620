#include "control/control_io.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/core.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/npy.hpp"

namespace tango::control {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

const char* kindName(ArrayKind kind) {
  switch (kind) {
    case ArrayKind::kDepth: return "depth";
    case ArrayKind::kTraversable: return "traversable mask";
    case ArrayKind::kGoalMask: return "goal mask";
    case ArrayKind::kInstances: return "instance image";
  }
  return "array";
}

bool isInteger(int depth) { return depth == CV_8U || depth == CV_8S || depth == CV_16U || depth == CV_16S || depth == CV_32S; }

}  // namespace

cv::Mat loadControlArray(const std::filesystem::path& path, ArrayKind kind, double png_depth_scale) {
  const std::string ext = lowerExtension(path);
  const std::string p = path.string();
  require(std::isfinite(png_depth_scale) && png_depth_scale > 0, "depth scale = {}: expected > 0 metres per unit",
          png_depth_scale);
  cv::Mat raw;
  if (ext == ".npy") raw = readNpy(path);
  else if (ext == ".png" || ext == ".tif" || ext == ".tiff") raw = readImage(path);
  else fail("'{}': unsupported {} file: expected .npy, .png, .tif or .tiff", p, kindName(kind));
  require(raw.channels() == 1, "'{}': {} has {} channels: expected a single-channel (H, W) array", p, kindName(kind),
          raw.channels());
  const int d = raw.depth();
  cv::Mat out;
  switch (kind) {
    case ArrayKind::kDepth:
      if (d == CV_32F || d == CV_64F) raw.convertTo(out, CV_32F);
      else if (d == CV_16U) raw.convertTo(out, CV_32F, png_depth_scale);
      else fail("'{}': depth of this type: expected float32/float64 metres or uint16 millimetres", p);
      break;
    case ArrayKind::kTraversable:
      require(isInteger(d), "'{}': traversable mask: expected a bool or integer array", p);
      out = (raw != 0) / 255;  // 0/255 → 0/1
      break;
    case ArrayKind::kGoalMask:
      require(isInteger(d) || d == CV_32F || d == CV_64F, "'{}': goal mask: expected a numeric array", p);
      raw.convertTo(out, CV_32F);
      break;
    case ArrayKind::kInstances:
      require(isInteger(d), "'{}': instance image: expected an integer array", p);
      raw.convertTo(out, CV_32S);
      break;
  }
  return out;
}

void loadSegmentsInput(const std::filesystem::path& path, ControlInput& input) {
  const std::string ext = lowerExtension(path), p = path.string();
  if (ext == ".npy" || ext == ".png") {
    const cv::Mat raw = ext == ".npy" ? readNpy(path) : readImage(path);
    if (raw.channels() == 1 && raw.cols == 3 && (raw.depth() == CV_32F || raw.depth() == CV_64F)) {
      cv::Mat rows;
      raw.convertTo(rows, CV_64F);
      std::vector<SegmentCost> segs;
      for (int i = 0; i < rows.rows; ++i)
        segs.push_back({rows.at<double>(i, 0), rows.at<double>(i, 1), rows.at<double>(i, 2)});
      input.segments = std::move(segs);
      return;
    }
    input.instances = loadControlArray(path, ArrayKind::kInstances);
    return;
  }
  const std::string text = readTextFile(p);
  std::vector<SegmentCost> segs;
  std::size_t start = 0;
  for (int n = 1; start < text.size(); ++n) {
    const std::size_t nl = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, nl - start);
    start = nl + 1;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& ch : line)
      if (ch == ',') ch = ' ';
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank or comment only
    std::istringstream ls(line);
    SegmentCost s;
    std::string extra;
    require(static_cast<bool>(ls >> s.cost >> s.x >> s.y) && !(ls >> extra), "'{}' line {}: '{}': expected 'cost x y'",
            p, n, line.substr(0, 80));
    segs.push_back(s);
  }
  input.segments = std::move(segs);
}

namespace {

nlohmann::json cellJson(BevCell c) { return {{"row", c.row}, {"col", c.col}}; }

}  // namespace

std::string controlOutputJson(const ControlOutput& out, bool cells) {
  nlohmann::json j;
  j["command"] = {{"v_m", out.command.v_m},
                  {"yaw_rad", out.command.yaw_rad},
                  {"yaw_deg", out.command.yaw_rad * 180.0 / std::numbers::pi},
                  {"yaw_convention", "positive = turn right"}};
  j["acting"] = toString(out.acting);
  j["reason"] = toString(out.reason);
  j["auto_switch"] = out.fallback_allowed;
  const TangoDebug& t = out.tango;
  const GoalPoint& g = t.goal;
  nlohmann::json tango = {
      {"reference_compat", t.reference_compat},
      {"points_used", t.bev.points_used},
      {"free_cells", t.bev.free.empty() ? 0 : cv::countNonZero(t.bev.free)},
      {"occupied_cells", t.bev.occupied.empty() ? 0 : cv::countNonZero(t.bev.occupied)},
      {"free_cells_after_erosion", t.free_cells},
      {"goal",
       {{"known", g.goal_known},
        {"has_depth", g.has_depth},
        {"min_cost", g.min_cost},
        {"pixel", {{"row", g.pixel_row}, {"col", g.pixel_col}}},
        {"tied_pixels", g.tied_pixels},
        {"depth_m", g.depth_m},
        {"camera_point_m", {g.camera_point.x(), g.camera_point.y(), g.camera_point.z()}},
        {"cell", cellJson(g.cell)}}},
      {"start_cell", cellJson(t.start)},
      {"path_cells", t.cells.size()},
      {"spline_used", t.path.spline_used},
      {"kept_points", t.path.kept_points},
      {"theta_target_rad", t.theta_target_rad}};
  if (cells) {
    nlohmann::json cl = nlohmann::json::array(), poses = nlohmann::json::array();
    for (const BevCell& c : t.cells) cl.push_back({c.row, c.col});
    for (const PathPose& p : t.path.poses) poses.push_back({p.x_m, p.z_m, p.heading_rad});
    tango["cells"] = cl;
    tango["smoothed_path_x_z_heading"] = poses;
  }
  j["tango"] = tango;
  if (out.acting == ActingController::kRoboHop) {
    j["robohop"] = {{"segments", out.robohop.segments.size()},
                    {"inliers", out.robohop.inliers},
                    {"degenerate", out.robohop.degenerate},
                    {"x_offset_px", out.robohop.x_offset_px}};
  }
  return j.dump(2);
}

std::string controlOutputText(const ControlOutput& out) {
  const TangoDebug& t = out.tango;
  const double deg = out.command.yaw_rad * 180.0 / std::numbers::pi;
  std::string s = fmt::format("controller: {} ({})\n", toString(out.acting), toString(out.reason));
  s += fmt::format("command: v {:.4f} m, yaw {:+.5f} rad ({:+.2f} deg, {})\n", out.command.v_m, out.command.yaw_rad,
                   deg, out.command.yaw_rad > 0 ? "right" : out.command.yaw_rad < 0 ? "left" : "straight");
  s += fmt::format("bev: {} points, {} free cells, {} after erosion\n", t.bev.points_used,
                   t.bev.free.empty() ? 0 : cv::countNonZero(t.bev.free), t.free_cells);
  s += fmt::format("goal: cost {} ({}), pixel (row {}, col {}), depth {:.3f} m, cell (row {}, col {})\n",
                   t.goal.min_cost, t.goal.goal_known ? "known" : "unknown", t.goal.pixel_row, t.goal.pixel_col,
                   t.goal.depth_m, t.goal.cell.row, t.goal.cell.col);
  if (!t.cells.empty())
    s += fmt::format("path: {} cells, {} kept, spline {}, target heading {:+.5f} rad\n", t.cells.size(),
                     t.path.kept_points, t.path.spline_used ? "yes" : "no", t.theta_target_rad);
  if (out.acting == ActingController::kRoboHop)
    s += fmt::format("robohop: {} segments, {} inliers{}, x offset {:+.2f} px\n", out.robohop.segments.size(),
                     out.robohop.inliers, out.robohop.degenerate ? " (degenerate)" : "", out.robohop.x_offset_px);
  return s;
}

}  // namespace tango::control
