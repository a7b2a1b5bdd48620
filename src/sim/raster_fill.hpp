#pragma once
// The rasterizer's polygon fill (internal to sim; tested through sim::Renderer). Inline
// and always inlined, so that it compiles into each CPU clone of the renderer's triangle
// loop: the AVX2 clone gets vector code for the pixel loop and
// rounding instructions for ceil and floor, with no call per triangle.
//
// Fills the pixels whose centres lie in the convex polygon `poly` (N = 3, or 4 for a
// triangle cut by the near plane; either winding) where the plane's key beats `key`,
// writing key, `tri` to `ids` and `tag` to `tags` (the renderer's shading class, so shading
// needs no per-pixel triangle lookup). Edges shared by two polygons leave no gaps (exactly
// antisymmetric edge functions). kRanked = false: on equal keys the pixel keeps what it
// holds, so the first polygon drawn wins. kRanked = true: on equal keys the lower `tri`
// (a rank >= 0; -1 = nothing) wins, whatever the drawing order, so drawing ranked polygons
// in any order gives what the unranked fill gives drawing them in rank order.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/raster.hpp"

namespace tango::sim::raster {

template <bool kRanked, int N>
[[gnu::always_inline]] inline int fillPolygon(const Vec2f* poly, const KeyPlane& plane, std::int32_t tri,
                                               std::int32_t tag, int width, int height, float* key, std::int32_t* ids,
                                               std::int32_t* tags) {
  float area2 = 0.0f, y_lo = poly[0].y(), y_hi = poly[0].y();
  for (int i = 0; i < N; ++i) {
    const Vec2f& p = poly[i];
    const Vec2f& q = poly[(i + 1) % N];
    area2 += p.x() * q.y() - q.x() * p.y();
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  if (!(area2 != 0.0f)) return 0;
  const float sign = area2 > 0.0f ? 1.0f : -1.0f;
  // Edge i: E(x, y) = A x + B y + C >= 0 inside; negating (A, B, C) is exact, so an edge
  // shared with a neighbour gives that neighbour the exact opposite function. On row y,
  // E = 0 at x = (-B y - C) / A: edges with A > 0 bound the row from the left, A < 0 from
  // the right; horizontal edges (A = 0) empty a row whose y lies outside them.
  float eb[N], ec[N], inv_a[N];
  bool left[N], right[N], flat[N];
  for (int i = 0; i < N; ++i) {
    const Vec2f& p = poly[i];
    const Vec2f& q = poly[(i + 1) % N];
    const float ea = sign * (p.y() - q.y());
    eb[i] = sign * (q.x() - p.x());
    ec[i] = sign * (p.x() * q.y() - p.y() * q.x());
    left[i] = ea > 0.0f, right[i] = ea < 0.0f, flat[i] = !left[i] && !right[i];
    inv_a[i] = flat[i] ? 0.0f : 1.0f / ea;
  }
  const int r0 = std::max(0, static_cast<int>(std::ceil(std::max(y_lo, -1.0f))));
  const int r1 = std::min(height - 1, static_cast<int>(std::floor(std::min(y_hi, static_cast<float>(height)))));
  const float x_max = static_cast<float>(width - 1);
  int tested = 0;
  for (int r = r0; r <= r1; ++r) {
    // Column bounds without branches (the edge classes vary from triangle to triangle):
    // xl = max(0, left crossings), xr = min(width - 1, right crossings), by the comparisons
    // std::max and std::min make, edge by edge.
    const float y = static_cast<float>(r);
    float xl = 0.0f, xr = x_max;
    bool empty = false;
    for (int i = 0; i < N; ++i) {
      const float num = -eb[i] * y - ec[i], x = num * inv_a[i];
      xl = left[i] & (xl < x) ? x : xl;
      xr = right[i] & (x < xr) ? x : xr;
      empty = empty | (flat[i] & (num > 0.0f));
    }
    if (empty || !(xl <= xr)) continue;
    const int c0 = static_cast<int>(std::ceil(xl)), c1 = static_cast<int>(std::floor(xr));
    tested += c1 - c0 + 1;
    const float k_row = plane.kv * y + plane.k0, ku = plane.ku;
    // Distinct buffers: no run-time alias checks before the vector loop.
    float* __restrict kr = key + static_cast<std::size_t>(r) * width;
    std::int32_t* __restrict ir = ids + static_cast<std::size_t>(r) * width;
    std::int32_t* __restrict tr = tags + static_cast<std::size_t>(r) * width;
    // Branch-free (bitwise tests, selects) so the loop vectorizes.
    for (int c = c0; c <= c1; ++c) {
      const float k = k_row + ku * static_cast<float>(c), old = kr[c];
      bool nearer = k > old;
      if constexpr (kRanked) nearer = nearer | ((k == old) & (tri < ir[c]));
      kr[c] = nearer ? k : old;
      ir[c] = nearer ? tri : ir[c];
      tr[c] = nearer ? tag : tr[c];
    }
  }
  return tested;
}

// fillPolygon for a polygon of n = 3 or 4 vertices. Both return the pixels they tested.
template <bool kRanked>
[[gnu::always_inline]] inline int fillConvex(const Vec2f* poly, int n, const KeyPlane& plane, std::int32_t tri,
                                              std::int32_t tag, int width, int height, float* key, std::int32_t* ids,
                                              std::int32_t* tags) {
  return n == 3 ? fillPolygon<kRanked, 3>(poly, plane, tri, tag, width, height, key, ids, tags)
                : fillPolygon<kRanked, 4>(poly, plane, tri, tag, width, height, key, ids, tags);
}

}  // namespace tango::sim::raster
