#include "control/goal_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <limits>

#include "core/error.hpp"

namespace tango::control {
namespace {
// Integer part of a cell coordinate without overflow for far points (clipped anyway).
int toIndex(double v) { return static_cast<int>(std::clamp(v, -1e6, 1e6)); }
}  // namespace

GoalPoint computeGoalPoint(const cv::Mat& depth, const cv::Mat& goal_mask, const Intrinsics& k, const BevConfig& bev,
                           bool reference_compat, double outlier_cost) {
  require(!depth.empty() && depth.type() == CV_32FC1, "depth: expected a non-empty CV_32FC1 image (metres)");
  require(!goal_mask.empty() && goal_mask.type() == CV_32FC1,
          "goal mask: expected a non-empty CV_32FC1 image of path-length costs, got type {}", goal_mask.type());
  require(goal_mask.size() == depth.size(), "goal mask is {}x{}, depth {}x{}: expected the same size", goal_mask.cols,
          goal_mask.rows, depth.cols, depth.rows);
  require(k.width == depth.cols && k.height == depth.rows, "depth is {}x{}, camera intrinsics {}x{}: expected the same size",
          depth.cols, depth.rows, k.width, k.height);

  // Finiteness on the float bits and the least cost first (both vectorise), then the
  // farthest depth among the least-cost pixels with its first and second pixel.
  const int w = depth.cols;
  std::uint32_t non_finite = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const std::uint32_t* bits = reinterpret_cast<const std::uint32_t*>(goal_mask.ptr<float>(r));
    for (int c = 0; c < w; ++c) non_finite |= static_cast<std::uint32_t>((bits[c] & 0x7f800000u) == 0x7f800000u);
  }
  if (non_finite) {
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < w; ++c)
        if (!std::isfinite(goal_mask.at<float>(r, c)))
          fail("goal mask at (row {}, col {}) = {}: expected a finite cost", r, c, goal_mask.at<float>(r, c));
  }
  double lowest = 0.0;
  cv::minMaxLoc(goal_mask, &lowest);  // SIMD; exact for float input
  const float best = static_cast<float>(lowest);
  float dmax = -std::numeric_limits<float>::infinity();
  int first = -1, second = -1, ties = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const float* g = goal_mask.ptr<float>(r);
    const float* d = depth.ptr<float>(r);
    int any = 0;  // most rows hold no least-cost pixel: a vectorised test skips them
    for (int c = 0; c < w; ++c) any |= g[c] == best;
    if (!any) continue;
    for (int c = 0; c < w; ++c) {
      if (g[c] != best) continue;
      if (d[c] > dmax) {
        dmax = d[c];
        first = r * w + c;
        second = -1;
        ties = 1;
      } else if (d[c] == dmax) {
        if (second < 0) second = r * w + c;
        ++ties;
      }
    }
  }
  if (first < 0) first = 0;  // only NaN depths among the goal pixels
  GoalPoint goal;
  goal.min_cost = best;
  goal.goal_known = best < outlier_cost;
  goal.tied_pixels = ties;
  int row = first / depth.cols, col = first % depth.cols;
  float d = dmax;
  if (reference_compat && second >= 0) {
    // torch.stack(indices)[mask] flattens to [r1, r2, ..., c1, c2, ...]; the reference
    // reads index 0 as the row and index 1 (= r2) as the column.
    const int r2 = second / depth.cols;
    if (r2 < depth.cols) {
      col = r2;
      d = depth.at<float>(row, col);
    }
  }
  goal.pixel_row = row;
  goal.pixel_col = col;
  goal.depth_m = d;
  goal.has_depth = d > 0.f && std::isfinite(d);
  const int cols = bev.cols(), rows = bev.rows();
  if (reference_compat) {
    const float ifx = static_cast<float>(1.0 / k.fx), ify = static_cast<float>(1.0 / k.fy);
    const float ox = static_cast<float>(-k.cx / k.fx), oy = static_cast<float>(-k.cy / k.fy);
    const float x = d * ((ifx * static_cast<float>(col) + 0.f) + ox);
    const float y = d * ((0.f + ify * static_cast<float>(row)) + oy);
    const float cs = static_cast<float>(bev.cell_size_m);
    goal.camera_point = Vec3d(x, y, d);
    goal.cell.col = std::clamp(toIndex(std::trunc(x / cs)) + cols / 2, 0, cols - 1);
    goal.cell.row = std::clamp(toIndex(std::trunc(d / cs)) - bev.z_offset_cells, 0, rows - 1);
  } else {
    goal.camera_point = k.unproject(col, row, d);
    const double cs = bev.cell_size_m;
    goal.cell.col = std::clamp(toIndex(std::floor(goal.camera_point.x() / cs)) + cols / 2, 0, cols - 1);
    goal.cell.row =
        std::clamp(toIndex(std::floor(goal.camera_point.z() / cs)) - bev.z_offset_cells, 0, rows - 1);
  }
  return goal;
}

}  // namespace tango::control
