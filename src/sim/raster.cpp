#include "sim/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tango::sim::raster {

int clipNear(const Vec3f in[3], float near, Vec3f out[4]) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec3f& a = in[i];
    const Vec3f& b = in[(i + 1) % 3];
    const bool a_in = a.z() >= near, b_in = b.z() >= near;
    if (a_in) out[n++] = a;
    if (a_in != b_in) {
      const Vec3f& p = a_in ? a : b;  // inside vertex first: canonical cut point
      const Vec3f& q = a_in ? b : a;
      const float t = (near - p.z()) / (q.z() - p.z());
      Vec3f cut = p + t * (q - p);
      cut.z() = near;
      out[n++] = cut;
    }
  }
  return n;
}

PerspectiveView::PerspectiveView(const Eigen::Isometry3d& world_from_camera, const Intrinsics& k, float near_m)
    : width(k.width),
      height(k.height),
      fx(static_cast<float>(k.fx)),
      fy(static_cast<float>(k.fy)),
      cx(static_cast<float>(k.cx)),
      cy(static_cast<float>(k.cy)),
      near(near_m) {
  const Eigen::Matrix3d r_wc = world_from_camera.linear();
  const Vec3d o = world_from_camera.translation();
  camera_from_world = r_wc.transpose().cast<float>();
  translation = (-(r_wc.transpose() * o)).cast<float>();
  origin = o.cast<float>();
  ray_du = (r_wc.col(0) / k.fx).cast<float>();
  ray_dv = (r_wc.col(1) / k.fy).cast<float>();
  ray0 = (r_wc.col(2) - r_wc.col(0) * (k.cx / k.fx) - r_wc.col(1) * (k.cy / k.fy)).cast<float>();
}

int PerspectiveView::clipAndProject(const Vec3f tri[3], Vec2f out[4]) const {
  Vec3f clipped[4];
  const int n = clipNear(tri, near, clipped);
  for (int i = 0; i < n; ++i) out[i] = project(clipped[i]);
  return n;
}

bool PerspectiveView::boxInFront(const Eigen::AlignedBox3f& box) const {
  for (int c = 0; c < 8; ++c)
    if (toView(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c))).z() < near + kInFrontMargin) return false;
  return true;
}

bool PerspectiveView::boxVisible(const Eigen::AlignedBox3f& box) const {
  // Outside if all corners are beyond one frustum plane (near, left, right, top, bottom).
  int out_near = 0, out_l = 0, out_r = 0, out_t = 0, out_b = 0;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  for (int c = 0; c < 8; ++c) {
    const Vec3f p = toView(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
    out_near += p.z() < near;
    out_l += fx * p.x() + (cx + 0.5f) * p.z() < 0.0f;
    out_r += fx * p.x() + (cx - w + 0.5f) * p.z() > 0.0f;
    out_t += fy * p.y() + (cy + 0.5f) * p.z() < 0.0f;
    out_b += fy * p.y() + (cy - h + 0.5f) * p.z() > 0.0f;
  }
  return out_near < 8 && out_l < 8 && out_r < 8 && out_t < 8 && out_b < 8;
}

bool PerspectiveView::screenBounds(const Eigen::AlignedBox3f& box, int& c0, int& r0, int& c1, int& r1,
                                   float& max_key) const {
  float u_lo = std::numeric_limits<float>::max(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo, z_lo = u_lo;
  for (int c = 0; c < 8; ++c) {
    const Vec3f p = toView(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
    if (p.z() < near) return false;
    const float u = fx * p.x() / p.z() + cx, v = fy * p.y() / p.z() + cy;
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u), v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
    z_lo = std::min(z_lo, p.z());
  }
  c0 = std::max(0, static_cast<int>(std::floor(u_lo)));
  c1 = std::min(width - 1, static_cast<int>(std::ceil(u_hi)));
  r0 = std::max(0, static_cast<int>(std::floor(v_lo)));
  r1 = std::min(height - 1, static_cast<int>(std::ceil(v_hi)));
  max_key = 1.0f / z_lo;
  return c0 <= c1 && r0 <= r1;
}

void TileKeys::build(const float* key, int width, int height) {
  tiles_x = (width + kTile - 1) / kTile;
  tiles_y = (height + kTile - 1) / kTile;
  min_key.assign(static_cast<std::size_t>(tiles_x) * tiles_y, std::numeric_limits<float>::max());
  update(key, width, height, 0, height - 1);
}

TANGO_SIMD_CLONES void TileKeys::update(const float* key, int width, int height, int row_lo, int row_hi) {
  row_lo = std::max(0, row_lo), row_hi = std::min(row_hi, height - 1);
  if (row_lo > row_hi) return;
  column_min.resize(static_cast<std::size_t>(width));
  for (int ty = row_lo / kTile; ty <= row_hi / kTile; ++ty) {
    // Min over the tile's rows per column (vectorized), then over each tile's columns.
    const int r0 = ty * kTile, r1 = std::min(height, r0 + kTile);
    std::copy(key + static_cast<std::size_t>(r0) * width, key + static_cast<std::size_t>(r0 + 1) * width,
              column_min.begin());
    for (int r = r0 + 1; r < r1; ++r) {
      const float* k = key + static_cast<std::size_t>(r) * width;
      for (int c = 0; c < width; ++c) column_min[c] = std::min(column_min[c], k[c]);
    }
    float* tiles = min_key.data() + static_cast<std::size_t>(ty) * tiles_x;
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int c0 = tx * kTile, c1 = std::min(width, c0 + kTile);
      float m = column_min[c0];
      for (int c = c0 + 1; c < c1; ++c) m = std::min(m, column_min[c]);
      tiles[tx] = m;
    }
  }
}

TopDownView::TopDownView(float x_min_, float z_min_, float metres_per_pixel, float max_height_, int width_, int height_)
    : width(width_), height(height_), x_min(x_min_), z_min(z_min_), mpp(metres_per_pixel), max_height(max_height_) {}

bool TopDownView::keyPlane(const Vec3f& n, float d, KeyPlane& out) const {
  // y = (d - nx x - nz z) / ny at x = x_min + (u + 0.5) mpp, z = z_min + (v + 0.5) mpp.
  if (!(std::abs(n.y()) > 1e-6f)) return false;
  out.ku = -n.x() * mpp / n.y();
  out.kv = -n.z() * mpp / n.y();
  out.k0 = (d - n.x() * (x_min + 0.5f * mpp) - n.z() * (z_min + 0.5f * mpp)) / n.y();
  return true;
}

int TopDownView::clipAndProject(const Vec3f tri[3], Vec2f out[4]) const {
  Vec3f clipped[4];
  const int n = clipNear(tri, 0.0f, clipped);
  for (int i = 0; i < n; ++i) out[i] = project(clipped[i]);
  return n;
}

bool TopDownView::boxVisible(const Eigen::AlignedBox3f& box) const {
  return box.min().y() <= max_height && box.max().x() >= x_min && box.min().x() <= x_min + width * mpp &&
         box.max().z() >= z_min && box.min().z() <= z_min + height * mpp;
}

}  // namespace tango::sim::raster
