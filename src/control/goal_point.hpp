#pragma once
// The metric sub-goal of the TANGO controller (docs/reference.md §11.4): the farthest pixel of the
// least-cost goal-mask region, unprojected and placed in the BEV grid.
#include <opencv2/core/mat.hpp>

#include "control/bev.hpp"
#include "core/camera.hpp"

namespace tango::control {

struct GoalPoint {
  float min_cost = 0.f;       // least value of the goal mask
  bool goal_known = false;    // min_cost < outlier_cost (else every pixel ties: the farthest point in view)
  bool has_depth = false;     // the chosen pixel has depth > 0 (false: no metric goal this step)
  int pixel_row = 0;          // chosen pixel (first in row-major order among the farthest)
  int pixel_col = 0;
  int tied_pixels = 0;        // pixels of the least-cost region at the farthest depth
  double depth_m = 0.0;       // its depth
  Vec3d camera_point = Vec3d::Zero();  // camera frame, metres
  BevCell cell;               // grid cell, clipped into the grid
};

// depth: CV_32FC1 metres (validated by the caller's projectToBev or here: finite, >= 0);
// goal_mask: CV_32FC1 path-length costs (finite; >= outlier_cost = unknown), same size.
// Reference: cell = trunc(X / cell) + cols/2, trunc(Z / cell) - z_offset, each clipped,
// computed in float32; and with >= 2 tied pixels the reference's mixed indices (the
// second pixel's row used as the column, docs/reference.md §11.4). Fixed: floor, as the BEV, and the
// first tied pixel. tango::Error on a wrong type, size or a non-finite cost.
GoalPoint computeGoalPoint(const cv::Mat& depth, const cv::Mat& goal_mask, const Intrinsics& intrinsics,
                           const BevConfig& bev, bool reference_compat, double outlier_cost);

}  // namespace tango::control
