#include "control/controller_vis.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::control {

namespace {

// Top-left pixel of a cell in a panel (row 0 at the bottom).
cv::Point cellOrigin(int row, int col, int rows, int px) { return {col * px, (rows - 1 - row) * px}; }

void fillCell(cv::Mat& panel, int row, int col, int rows, int px, const cv::Scalar& colour) {
  cv::rectangle(panel, cv::Rect(cellOrigin(row, col, rows, px), cv::Size(px, px)), colour, cv::FILLED);
}

// Panel coordinates of a smoothed-path point (inverse of cellPosition, in fractional cells).
cv::Point2f pathPoint(const PathPose& p, const BevConfig& bev, bool compat, int rows, int px) {
  const double cs = bev.cell_size_m;
  double col = (p.x_m + bev.x_half_width_m) / cs, row = p.z_m / cs;
  if (!compat) {
    col -= 0.5;
    row -= bev.z_offset_cells + 0.5;
  }
  return {static_cast<float>((col + 0.5) * px), static_cast<float>((rows - 1 - row + 0.5) * px)};
}

}  // namespace

cv::Mat renderControlDebug(const ControlOutput& out, const BevConfig& bev, int px) {
  const TangoDebug& t = out.tango;
  require(px >= 1 && px <= 64, "renderControlDebug: cell_px = {}: expected in [1, 64]", px);
  require(!t.bev.free.empty() && !t.eroded.empty() && t.bev.free.size() == t.eroded.size(),
          "renderControlDebug: the step has no BEV (RoboHop alone?)");
  const int rows = t.bev.free.rows, cols = t.bev.free.cols, header = 18;
  cv::Mat img(header + rows * px, 2 * cols * px + px, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat left = img(cv::Rect(0, header, cols * px, rows * px));
  cv::Mat right = img(cv::Rect(cols * px + px, header, cols * px, rows * px));
  left.setTo(cv::Scalar(0, 0, 0));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (t.bev.occupied.at<std::uint8_t>(r, c)) fillCell(left, r, c, rows, px, {200, 40, 40});
      else if (t.eroded.at<std::uint8_t>(r, c)) fillCell(left, r, c, rows, px, {150, 230, 150});
      else if (t.bev.free.at<std::uint8_t>(r, c)) fillCell(left, r, c, rows, px, {40, 110, 40});
      const double cost = t.cost.empty() ? bev.cost_scale : t.cost.at<float>(r, c);
      const int grey = static_cast<int>(std::lround(255.0 * (1.0 - std::clamp(cost / bev.cost_scale, 0.0, 1.0))));
      fillCell(right, r, c, rows, px, {static_cast<double>(grey), static_cast<double>(grey), static_cast<double>(grey)});
    }
  for (const BevCell& c : t.cells) fillCell(right, c.row, c.col, rows, px, {60, 90, 255});
  for (std::size_t i = 1; i < t.path.poses.size(); ++i)
    cv::line(right, pathPoint(t.path.poses[i - 1], bev, t.reference_compat, rows, px),
             pathPoint(t.path.poses[i], bev, t.reference_compat, rows, px), {255, 220, 0}, std::max(1, px / 3),
             cv::LINE_AA);
  for (cv::Mat* panel : {&left, &right}) {
    fillCell(*panel, t.start.row, t.start.col, rows, px, {0, 230, 230});
    fillCell(*panel, t.goal.cell.row, t.goal.cell.col, rows, px, {230, 0, 230});
  }
  const std::string text = fmt::format("{} ({})  v {:.3f} m  yaw {:+.4f} rad", toString(out.acting),
                                       toString(out.reason), out.command.v_m, out.command.yaw_rad);
  cv::putText(img, text, {4, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {255, 255, 255}, 1, cv::LINE_AA);
  return img;
}

}  // namespace tango::control
