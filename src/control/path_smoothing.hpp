#pragma once
// From grid cells to a smooth metric path with headings (docs/reference.md §11.6): keep every
// `stride`-th cell, fit an interpolating cubic spline x(t), z(t), sample it, and give each
// sample the heading of the step that reaches it.
#include <vector>

#include "control/bev.hpp"

namespace tango::control {

// One sample of the smoothed path, camera frame on the floor: x right, z forward (metres);
// heading = atan2(dx, dz) of the step from the previous sample, 0 = straight ahead,
// positive = to the right. The first sample has heading 0 (the robot's own heading).
struct PathPose {
  double x_m = 0.0;
  double z_m = 0.0;
  double heading_rad = 0.0;
};

struct SmoothedPath {
  std::vector<PathPose> poses;  // `samples` poses, or the kept points when no spline was fitted
  int kept_points = 0;          // cells left after subsampling
  bool spline_used = false;     // false: the raw kept points (reference: fewer than 4)
};

// Metric position of a cell. Reference: x = -x_half_width + cell * col, z = cell * row (the
// cell's near-left corner, without the row offset; docs/reference.md §11.1). Fixed: the cell centre,
// z including the z_offset_cells rows before row 0.
PathPose cellPosition(BevCell cell, const BevConfig& bev, bool reference_compat);

// Not-a-knot cubic interpolation of (t_i, y_i), i = 0..m-1, t strictly increasing, m >= 4
// (with m = 4 the single cubic through the points, as scipy's splrep(k=3, s=0)), evaluated
// at each of `at` (inside [t_0, t_{m-1}]) into `out`. tango::Error on bad input.
void notAKnotSpline(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& at,
                    std::vector<double>& out);

// Smooths `cells` (start first, >= 2 cells). Reference: spline parameter = cumulative
// squared step length / m, no spline for m < 4 (scipy raises and the reference keeps the
// raw points), goal cell dropped by the stride. Fixed: parameter = cumulative arc length,
// the last cell always kept, m = 2 or 3 sampled on the line / parabola through the points.
void smoothPath(const std::vector<BevCell>& cells, const BevConfig& bev, int stride, int samples,
                bool reference_compat, SmoothedPath& out);

}  // namespace tango::control
