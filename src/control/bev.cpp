#include "control/bev.hpp"

#include <cfloat>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace tango::control {

int BevConfig::cols() const { return static_cast<int>(std::lround(2.0 * x_half_width_m / cell_size_m)); }
int BevConfig::rows() const { return static_cast<int>(std::lround(z_max_m / cell_size_m)); }

void BevConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(cell_size_m) && cell_size_m >= 0.01 && cell_size_m <= 1.0, "{} = {}: expected in [0.01, 1]",
          key("cell_size_m"), cell_size_m);
  require(std::isfinite(x_half_width_m) && x_half_width_m > 0.0 && x_half_width_m <= 100.0,
          "{} = {}: expected in (0, 100]", key("x_half_width_m"), x_half_width_m);
  require(std::isfinite(z_max_m) && z_max_m > 0.0 && z_max_m <= 100.0, "{} = {}: expected in (0, 100]", key("z_max_m"),
          z_max_m);
  require(cols() >= 4 && cols() <= 2048 && rows() >= 4 && rows() <= 2048,
          "{} = {} and {} = {} give {} x {} cells: expected 4 to 2048 cells per side", key("cell_size_m"), cell_size_m,
          key("x_half_width_m"), x_half_width_m, rows(), cols());
  require(cols() % 2 == 0, "{} = {}: expected a whole number of cells per side", key("x_half_width_m"), x_half_width_m);
  require(z_offset_cells >= 0 && z_offset_cells < rows(), "{} = {}: expected in [0, {})", key("z_offset_cells"),
          z_offset_cells, rows());
  require(std::isfinite(y_max_m) && y_max_m > 0.0, "{} = {}: expected > 0", key("y_max_m"), y_max_m);
  require(std::isfinite(camera_height_m) && camera_height_m > 0.0 && camera_height_m < 10.0,
          "{} = {}: expected in (0, 10)", key("camera_height_m"), camera_height_m);
  require(std::isfinite(robot_height_m) && robot_height_m > 0.0 && robot_height_m < 10.0,
          "{} = {}: expected in (0, 10)", key("robot_height_m"), robot_height_m);
  require(erosion_cells >= 1 && erosion_cells <= 9, "{} = {}: expected in [1, 9]", key("erosion_cells"), erosion_cells);
  require(blur_cells >= 1 && blur_cells <= 15 && blur_cells % 2 == 1, "{} = {}: expected odd, in [1, 15]",
          key("blur_cells"), blur_cells);
  require(std::isfinite(cost_scale) && cost_scale > 0.0, "{} = {}: expected > 0", key("cost_scale"), cost_scale);
}

BevRays bevRays(const Intrinsics& k, bool reference_compat) {
  require(k.width > 0 && k.height > 0 && k.fx > 0 && k.fy > 0, "intrinsics {}x{} fx={} fy={}: expected a valid camera",
          k.width, k.height, k.fx, k.fy);
  BevRays rays;
  rays.ray_x.resize(k.width);
  rays.ray_y.resize(k.height);
  if (reference_compat) {
    // The reference multiplies K^-1 (first row [1/fx, 0, -cx/fx]) with [u, v, 1].
    const double ifx = 1.0 / k.fx, ify = 1.0 / k.fy;
    const double ox = -k.cx / k.fx, oy = -k.cy / k.fy;
    for (int c = 0; c < k.width; ++c) rays.ray_x[c] = (ifx * c + 0.0) + ox;
    for (int r = 0; r < k.height; ++r) rays.ray_y[r] = (0.0 + ify * r) + oy;
  } else {
    for (int c = 0; c < k.width; ++c) rays.ray_x[c] = (c - k.cx) / k.fx;
    for (int r = 0; r < k.height; ++r) rays.ray_y[r] = (r - k.cy) / k.fy;
  }
  return rays;
}

namespace {

// floor(v / cell), exact: no division when the cell is a power of two, and an integer
// floor instead of std::floor (a libm call on baseline x86-64). |v / cell| < 2^31 here.
struct CellIndexer {
  double cell, inv;
  bool pow2;
  explicit CellIndexer(double cell_size) : cell(cell_size), inv(1.0 / cell_size) {
    int e = 0;
    pow2 = std::frexp(cell_size, &e) == 0.5;
  }
  int operator()(double v) const {
    const double q = pow2 ? v * inv : v / cell;
    const int i = static_cast<int>(q);
    return i - (q < i);
  }
};

}  // namespace

void projectToBev(const cv::Mat& depth, const cv::Mat& traversable, const BevRays& rays, const BevConfig& config,
                  bool reference_compat, BevGrids& out) {
  require(!depth.empty() && depth.type() == CV_32FC1, "depth: expected a non-empty CV_32FC1 image (metres), got type {}",
          depth.type());
  require(!traversable.empty() && traversable.type() == CV_8UC1,
          "traversable: expected a non-empty CV_8UC1 mask, got type {}", traversable.type());
  require(traversable.size() == depth.size(), "traversable is {}x{}, depth {}x{}: expected the same size",
          traversable.cols, traversable.rows, depth.cols, depth.rows);
  require(static_cast<int>(rays.ray_x.size()) == depth.cols && static_cast<int>(rays.ray_y.size()) == depth.rows,
          "depth is {}x{}, camera intrinsics {}x{}: expected the same size", depth.cols, depth.rows, rays.ray_x.size(),
          rays.ray_y.size());
  // Validation first, on the float bits (vectorises): +0 .. +max and -0 are valid depths.
  std::uint32_t bad = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const std::uint32_t* bits = reinterpret_cast<const std::uint32_t*>(depth.ptr<float>(r));
    for (int c = 0; c < depth.cols; ++c)
      bad |= static_cast<std::uint32_t>((bits[c] >= 0x7f800000u) & (bits[c] != 0x80000000u));
  }
  if (bad) {
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < depth.cols; ++c) {
        const float d = depth.at<float>(r, c);
        if (!(d >= 0.f && d <= FLT_MAX)) fail("depth at (row {}, col {}) = {}: expected finite and >= 0", r, c, d);
      }
  }

  const int rows = config.rows(), cols = config.cols();
  // Traversable hits go to `free`, others to `occupied`; free &= !occupied at the end.
  out.free.create(rows, cols, CV_8UC1);
  out.occupied.create(rows, cols, CV_8UC1);
  out.free.setTo(0);
  out.occupied.setTo(0);
  std::uint8_t* hits = out.free.ptr<std::uint8_t>();
  std::uint8_t* occ_hits = out.occupied.ptr<std::uint8_t>();

  const CellIndexer index(config.cell_size_m);
  const double xh = config.x_half_width_m, zmax = config.z_max_m, ymax = config.y_max_m;
  // Reference: 0 < Y (below the optical axis). Fixed: below robot height above the floor.
  const double ymin = reference_compat ? 0.0 : config.camera_height_m - config.robot_height_m;
  const int col_shift = cols / 2, row_shift = config.z_offset_cells;
  int used = 0;
  const double* ray_x = rays.ray_x.data();
  for (int r = 0; r < depth.rows; ++r) {
    const float* dp = depth.ptr<float>(r);
    const std::uint8_t* tp = traversable.ptr<std::uint8_t>(r);
    const double ry = rays.ray_y[r];
    for (int c = 0; c < depth.cols; ++c) {
      const double z = dp[c];  // planar depth; 0 = no hit
      if (!(z > 0.0 && z < zmax)) continue;
      const double y = ry * z;
      const double x = ray_x[c] * z;
      if (!(y > ymin && y < ymax && x > -xh && x < xh)) continue;
      int row = index(z) - row_shift;
      if (row < 0) row = reference_compat ? row + rows : 0;  // the reference wraps (negative index)
      if (row < 0 || row >= rows) continue;
      const int col = index(x) + col_shift;
      if (col < 0 || col >= cols) continue;
      ++used;
      // Plain stores (no read-modify-write chain between pixels of the same cell).
      (tp[c] ? hits : occ_hits)[row * cols + col] = 1;
    }
  }
  for (int i = 0; i < rows * cols; ++i) hits[i] = static_cast<std::uint8_t>(hits[i] & (occ_hits[i] ^ 1));
  out.points_used = used;
}

}  // namespace tango::control
