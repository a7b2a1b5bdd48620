#pragma once
// Bird's-eye-view (BEV) traversability grid of the TANGO controller (docs/reference.md §11.1-11.2).
//
// Grid geometry (camera frame: x right, y down, z forward): `cols` columns cover
// X in (-x_half_width_m, x_half_width_m), column of X = floor(X / cell) + cols / 2;
// `rows` rows, row of Z = floor(Z / cell) - z_offset_cells, so row 0 starts
// z_offset_cells cells ahead of the camera (the reference's grid_shift of -3 rows).
// With the defaults: 80 x 80 cells of 0.125 m, row 0 = Z in [0.375, 0.5), start cell
// (col 40, row 0). Grids are CV_8UC1, rows = z (row 0 nearest), cols = x.
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/camera.hpp"
#include "core/config_key.hpp"

namespace tango::control {

struct BevConfig {
  double cell_size_m = 0.125;   // edge of one BEV cell
  double x_half_width_m = 5.0;  // lateral extent: X in (-x_half_width_m, x_half_width_m)
  double z_max_m = 10.0;        // forward extent: Z in (0, z_max_m); rows = z_max_m / cell_size_m
  int z_offset_cells = 3;       // row 0 starts this many cells ahead of the camera (reference grid_shift)
  double y_max_m = 10.0;        // points farther than this below the camera are ignored
  double camera_height_m = 0.4;  // optical centre above the floor (fixed mode only)
  double robot_height_m = 1.5;   // points below this height above the floor are obstacles (fixed mode only)
  int erosion_cells = 2;         // safety-margin erosion kernel edge (kornia origin k/2); 1 = none
  int blur_cells = 5;            // box-blur kernel edge (odd), BORDER_REFLECT_101
  double cost_scale = 1000.0;    // cost = (1 - blur) * cost_scale + 1

  int cols() const;  // 80 with the defaults
  int rows() const;  // 80 with the defaults
  void validate(const ConfigKey& key = {}) const;  // throws tango::Error: "bev.cell_size_m = -0.1: expected > 0"
  template <class V>
  void visit(V&& v) {
    v("cell_size_m", cell_size_m, "edge of one BEV cell, metres");
    v("x_half_width_m", x_half_width_m, "lateral half-extent of the grid, metres");
    v("z_max_m", z_max_m, "forward extent of the grid, metres");
    v("z_offset_cells", z_offset_cells, "row 0 starts this many cells ahead of the camera");
    v("y_max_m", y_max_m, "points farther below the camera than this are ignored, metres");
    v("camera_height_m", camera_height_m, "camera above the floor, metres (fixed mode)");
    v("robot_height_m", robot_height_m, "obstacle points lie below this height above the floor, metres (fixed mode)");
    v("erosion_cells", erosion_cells, "safety-margin erosion kernel edge, cells (1 = none)");
    v("blur_cells", blur_cells, "box-blur kernel edge, cells (odd)");
    v("cost_scale", cost_scale, "cost = (1 - blur) * cost_scale + 1");
  }
};

// Cell of a camera-frame point (X, Z), floor-based (docs/reference.md §11.1); may be out of range.
struct BevCell {
  int row = 0;
  int col = 0;
  bool operator==(const BevCell&) const = default;
};

// Occupancy of one frame: `free` = 1 where >= 1 traversable point and no
// non-traversable point fell (docs/reference.md §11.2 step 5); `occupied` = 1 where >= 1
// non-traversable point fell. Buffers are reused across calls of projectToBev.
struct BevGrids {
  cv::Mat free;      // CV_8UC1 rows x cols, 0/1
  cv::Mat occupied;  // CV_8UC1 rows x cols, 0/1
  int points_used = 0;  // pixels that fell inside the grid
};

// Per-column and per-row ray factors so that X = ray_x[c] * d, Y = ray_y[r] * d. In
// reference_compat they are the rows of the reference's K^-1 [u, v, 1] (u = col, v = row).
struct BevRays {
  std::vector<double> ray_x;  // width entries
  std::vector<double> ray_y;  // height entries
};
BevRays bevRays(const Intrinsics& intrinsics, bool reference_compat);

// Projects every pixel with depth > 0 and fills `out`. With reference_compat (the
// controller's flag) only points below the optical axis (0 < Y < y_max_m) enter the grid
// and points closer than row 0 wrap to the far rows (the reference's negative indexing);
// otherwise points between the floor and robot_height_m count, even above the camera,
// and near points are clamped into row 0. depth: CV_32FC1 metres (0 = no
// hit); traversable: CV_8UC1 (nonzero = traversable), same size as depth and as `rays`.
// tango::Error on a wrong type or size, or on a NaN, infinite or negative depth
// (naming the pixel).
void projectToBev(const cv::Mat& depth, const cv::Mat& traversable, const BevRays& rays,
                  const BevConfig& config, bool reference_compat, BevGrids& out);

}  // namespace tango::control
