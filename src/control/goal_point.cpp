#include "control/goal_point.hpp"

#include <algorithm>
#include <cmath>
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

  // One pass: least cost, farthest depth among it, first and second pixel at that depth.
  float best = std::numeric_limits<float>::infinity();
  float dmax = -1.f;
  int first = -1, second = -1, ties = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const float* g = goal_mask.ptr<float>(r);
    const float* d = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const float v = g[c];
      if (!std::isfinite(v)) fail("goal mask at (row {}, col {}) = {}: expected a finite cost", r, c, v);
      const int p = r * depth.cols + c;
      if (v < best) {
        best = v;
        dmax = d[c];
        first = p;
        second = -1;
        ties = 1;
      } else if (v == best) {
        if (d[c] > dmax) {
          dmax = d[c];
          first = p;
          second = -1;
          ties = 1;
        } else if (d[c] == dmax) {
          if (second < 0) second = p;
          ++ties;
        }
      }
    }
  }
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
