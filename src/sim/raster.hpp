#pragma once
// Rasterizer internals shared by the renderer's pinhole and top-down views (not part
// of the public API; tested through sim::Renderer).
//
// A view maps world points to "view" coordinates (x, y, depth) where depth >= near is
// the visible side, projects them to pixel coordinates (u = column, v = row, pixel
// centres at integers), and gives for a plane n·p = d its "key": a value affine in
// (u, v) that grows towards the viewer (1/z for the pinhole camera, height for the
// top-down view), so depth testing and depth recovery need no vertex interpolation.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/camera.hpp"
#include "core/geometry.hpp"
#include "core/simd.hpp"  // TANGO_SIMD_CLONES on the hot loops

namespace tango::sim::raster {

// boxInFront keeps boxes this far (metres) from the near plane, so rounding in the vertex
// transforms never puts a vertex of a box "in front" behind the plane.
constexpr float kInFrontMargin = 1e-3f;

struct KeyPlane {
  float ku = 0, kv = 0, k0 = 0;  // key(u, v) = ku u + kv v + k0
};

// Clips triangle `in` (view coordinates) to depth >= near; returns the vertex count
// of `out` (0, 3 or 4). Cut points are interpolated from the inside vertex, so an edge
// shared by two triangles is cut at bit-identical points.
int clipNear(const Vec3f in[3], float near, Vec3f out[4]);

// The polygon fill: raster_fill.hpp.

// Occlusion culling with a coarse buffer: per kTile x kTile pixel tile, the smallest
// (farthest) key written so far. An object whose nearest possible key is below that
// of every tile under its screen rectangle is hidden.
constexpr int kTile = 8;
struct TileKeys {
  int tiles_x = 0, tiles_y = 0;
  std::vector<float> min_key;
  std::vector<float> column_min;  // update()'s scratch
  void build(const float* key, int width, int height);
  // Updates the tiles of pixel rows [row_lo, row_hi] (none if row_lo > row_hi) of a buffer
  // built for this image size: enough when no other row changed since.
  void update(const float* key, int width, int height, int row_lo, int row_hi);
  // Hidden: every tile meeting pixels [c0, c1] x [r0, r1] already holds keys > max_key.
  bool hides(int c0, int r0, int c1, int r1, float max_key) const {
    for (int ty = r0 / kTile; ty <= r1 / kTile; ++ty)
      for (int tx = c0 / kTile; tx <= c1 / kTile; ++tx)
        if (!(min_key[static_cast<std::size_t>(ty) * tiles_x + tx] > max_key)) return false;
    return true;
  }
  // Hidden: a polygon of this plane that can only take pixels of [c0, c1] x [r0, r1] (within
  // the image) has a key below what they hold at each. The plane's largest key over the
  // rectangle is bounded with room for the rounding of the fill's per-pixel key (a few ulps
  // of the terms' magnitudes), so a hidden polygon would not have taken a pixel, ties included.
  bool hidesPlane(int c0, int r0, int c1, int r1, const KeyPlane& p) const {
    const float u0 = static_cast<float>(c0), u1 = static_cast<float>(c1), v0 = static_cast<float>(r0),
                v1 = static_cast<float>(r1);
    const float k_max = p.k0 + std::max(p.kv * v0, p.kv * v1) + std::max(p.ku * u0, p.ku * u1);
    const float rounding = 1e-6f * (std::abs(p.k0) + std::abs(p.kv) * v1 + std::abs(p.ku) * u1);
    return hides(c0, r0, c1, r1, k_max + rounding);
  }
};

// Pinhole camera (core/camera.hpp) at world_from_camera.
struct PerspectiveView {
  static constexpr float kEmptyKey = 0.0f;
  static constexpr bool kOcclusionCulling = true;
  PerspectiveView(const Eigen::Isometry3d& world_from_camera, const Intrinsics& k, float near);

  int width = 0, height = 0;
  Eigen::Matrix3f camera_from_world;
  Vec3f translation;  // camera_from_world translation
  Vec3f origin;       // camera centre, world
  float fx, fy, cx, cy, near;
  Vec3f ray0, ray_du, ray_dv;  // world direction of the ray with camera z = 1 at (u, v): ray0 + u du + v dv

  Vec3f toView(const Vec3f& p) const { return camera_from_world * p + translation; }
  // > 0 when the camera is on the front side of the plane n·p = d (0: in the plane).
  float frontSide(const Vec3f& n, float d) const { return n.dot(origin) - d; }
  // Inline: it runs once per triangle drawn, in the CPU clones of the triangle loop.
  bool keyPlane(const Vec3f& n, float d, KeyPlane& out) const {
    // Camera-frame plane n_c · x = d_c; along the ray z (x', y', 1): 1/z = n_c·(x', y', 1) / d_c.
    const Vec3f nc = camera_from_world * n;
    const float dc = d - n.dot(origin);
    if (!(std::abs(dc) > 1e-7f)) return false;
    out.ku = nc.x() / (fx * dc);
    out.kv = nc.y() / (fy * dc);
    out.k0 = (nc.z() - nc.x() * cx / fx - nc.y() * cy / fy) / dc;
    return true;
  }
  // Pixel coordinates of a view point in front of the near plane (clipAndProject's formula).
  Vec2f project(const Vec3f& p) const {
    const float iz = 1.0f / p.z();
    return {fx * p.x() * iz + cx, fy * p.y() * iz + cy};
  }
  int clipAndProject(const Vec3f tri[3], Vec2f out[4]) const;
  bool boxVisible(const Eigen::AlignedBox3f& box) const;
  // No point of the box lies behind the near plane: its triangles need no clipping.
  bool boxInFront(const Eigen::AlignedBox3f& box) const;
  // The viewer stands within the box's x-z extent: such objects (the room around the
  // camera) are drawn first, as occluders.
  bool surrounds(const Eigen::AlignedBox3f& box) const {
    return origin.x() >= box.min().x() && origin.x() <= box.max().x() && origin.z() >= box.min().z() &&
           origin.z() <= box.max().z();
  }
  // Pixel rectangle (clamped to the image) and largest key (nearest depth) of the box;
  // false when part of it lies behind the near plane (no bound: draw it).
  bool screenBounds(const Eigen::AlignedBox3f& box, int& c0, int& r0, int& c1, int& r1, float& max_key) const;
};

// Orthographic view from above of [x_min, x_min + width mpp] × [z_min, z_min + height mpp]
// (rows = +z), keeping geometry below max_height. Key = height y.
struct TopDownView {
  static constexpr float kEmptyKey = -std::numeric_limits<float>::infinity();
  static constexpr bool kOcclusionCulling = false;
  bool surrounds(const Eigen::AlignedBox3f&) const { return true; }
  bool screenBounds(const Eigen::AlignedBox3f&, int&, int&, int&, int&, float&) const { return false; }
  TopDownView(float x_min, float z_min, float metres_per_pixel, float max_height, int width, int height);

  int width = 0, height = 0;
  float x_min, z_min, mpp, max_height;

  Vec3f toView(const Vec3f& p) const { return {p.x(), p.z(), max_height - p.y()}; }
  float frontSide(const Vec3f& n, float /*d*/) const { return n.y(); }
  bool keyPlane(const Vec3f& n, float d, KeyPlane& out) const;
  Vec2f project(const Vec3f& p) const { return {(p.x() - x_min) / mpp - 0.5f, (p.y() - z_min) / mpp - 0.5f}; }
  int clipAndProject(const Vec3f tri[3], Vec2f out[4]) const;
  bool boxVisible(const Eigen::AlignedBox3f& box) const;
  bool boxInFront(const Eigen::AlignedBox3f& box) const { return box.max().y() <= max_height - kInFrontMargin; }
  Vec3f worldPoint(int col, int row, float key) const {
    return {x_min + (static_cast<float>(col) + 0.5f) * mpp, key, z_min + (static_cast<float>(row) + 0.5f) * mpp};
  }
};

}  // namespace tango::sim::raster
