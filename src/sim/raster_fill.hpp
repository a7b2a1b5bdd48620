#pragma once
// The rasterizer's polygon fill (internal to sim; tested through sim::Renderer). Inline
// and always inlined, so that it compiles into each CPU clone of the renderer's triangle
// loop, with no call per triangle. Row bounds are found eight rows at a time and pixels
// filled eight at a time (dense meshes: triangles a few pixels across, where per-row and
// per-pixel loops would cost more than the work).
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
#include <cstring>
#include <limits>

#include "sim/raster.hpp"

namespace tango::sim::raster {

// Eight lanes of GCC / Clang vector extensions: AVX in the AVX2 clone, SSE pairs in the
// default one; each lane rounds as the scalar code it replaces. The helpers are always
// inlined: GCC's note that 32-byte vector arguments have no fixed ABI does not apply (and
// is reported where the including file ends, so it stays off there; renderer.cpp only).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
constexpr int kLanes = 8;
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
constexpr F8 kLaneF = {0, 1, 2, 3, 4, 5, 6, 7};
constexpr I8 kLane = {0, 1, 2, 3, 4, 5, 6, 7};
// The fill reads and writes back whole groups of eight pixels: buffers hold this many more
// elements than pixels, so a group at the end of the last row stays inside.
constexpr int kFillPadding = kLanes;

[[gnu::always_inline]] inline F8 splat(float x) { return F8{} + x; }
[[gnu::always_inline]] inline F8 select(I8 mask, F8 a, F8 b) {
  return reinterpret_cast<F8>((mask & reinterpret_cast<I8>(a)) | (~mask & reinterpret_cast<I8>(b)));
}
[[gnu::always_inline]] inline I8 select(I8 mask, I8 a, I8 b) { return (mask & a) | (~mask & b); }
// ceil and floor of x in [0, 2^23): truncation, plus one where that lost a fraction.
[[gnu::always_inline]] inline I8 floorNonNegative(F8 x) { return __builtin_convertvector(x, I8); }
[[gnu::always_inline]] inline I8 ceilNonNegative(F8 x) {
  const I8 t = __builtin_convertvector(x, I8);
  return t - (__builtin_convertvector(t, F8) < x);  // a true comparison is -1
}
template <class V, class T>
[[gnu::always_inline]] inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V, class T>
[[gnu::always_inline]] inline void store(T* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

// Pixels [c0, c1] of one row (key row: k_row + ku c), eight at a time; lanes past c1 write
// back what they read.
template <bool kRanked>
[[gnu::always_inline]] inline void fillRow(float* key, std::int32_t* ids, std::int32_t* tags, int c0, int c1,
                                           float k_row, float ku, std::int32_t tri, std::int32_t tag) {
  for (int c = c0; c <= c1; c += kLanes) {
    const F8 k = k_row + ku * (static_cast<float>(c) + kLaneF), old = load<F8>(key + c);
    const I8 old_ids = load<I8>(ids + c);
    I8 nearer = k > old;
    if constexpr (kRanked) nearer |= (k == old) & (tri < old_ids);
    nearer &= kLane < I8{} + (c1 - c + 1);
    store(key + c, select(nearer, k, old));
    store(ids + c, select(nearer, I8{} + tri, old_ids));
    store(tags + c, select(nearer, I8{} + tag, load<I8>(tags + c)));
  }
}

// What a fill tested: pixels, and the rows they lie in (none: row_lo > row_hi).
struct FillCount {
  int pixels = 0, row_lo = std::numeric_limits<int>::max(), row_hi = -1;
  void add(const FillCount& o) {
    pixels += o.pixels;
    row_lo = std::min(row_lo, o.row_lo);
    row_hi = std::max(row_hi, o.row_hi);
  }
};

template <bool kRanked, int N>
[[gnu::always_inline]] inline FillCount fillPolygon(const Vec2f* poly, const KeyPlane& plane, std::int32_t tri,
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
  if (!(area2 != 0.0f)) return {};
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
  FillCount tested;
  for (int rb = r0; rb <= r1; rb += kLanes) {
    // Column bounds of eight rows at once: xl = max(0, left crossings), xr = min(width - 1,
    // right crossings), by the comparisons std::max and std::min make, edge by edge.
    const F8 y = static_cast<float>(rb) + kLaneF;
    F8 xl = splat(0.0f), xr = splat(x_max);
    I8 empty = {};
    for (int i = 0; i < N; ++i) {
      const F8 num = -eb[i] * y - ec[i], x = num * inv_a[i];
      if (left[i])
        xl = select(xl < x, x, xl);
      else if (right[i])
        xr = select(x < xr, x, xr);
      else
        empty |= num > splat(0.0f);
    }
    const I8 fill = ~empty & (xl <= xr);  // then 0 <= xl <= xr <= width - 1
    alignas(32) std::int32_t c0s[kLanes], c1s[kLanes];
    store(c0s, ceilNonNegative(select(fill, xl, splat(1.0f))));
    store(c1s, floorNonNegative(select(fill, xr, splat(0.0f))));
    const int rows = std::min(kLanes, r1 - rb + 1);
    for (int j = 0; j < rows; ++j) {
      if (c0s[j] > c1s[j]) continue;
      const int r = rb + j;
      tested.pixels += c1s[j] - c0s[j] + 1;
      tested.row_lo = std::min(tested.row_lo, r), tested.row_hi = r;
      const float k_row = plane.kv * static_cast<float>(r) + plane.k0;
      const std::size_t row = static_cast<std::size_t>(r) * width;
      fillRow<kRanked>(key + row, ids + row, tags + row, c0s[j], c1s[j], k_row, plane.ku, tri, tag);
    }
  }
  return tested;
}

// fillPolygon for a polygon of n = 3 or 4 vertices.
template <bool kRanked>
[[gnu::always_inline]] inline FillCount fillConvex(const Vec2f* poly, int n, const KeyPlane& plane, std::int32_t tri,
                                              std::int32_t tag, int width, int height, float* key, std::int32_t* ids,
                                              std::int32_t* tags) {
  return n == 3 ? fillPolygon<kRanked, 3>(poly, plane, tri, tag, width, height, key, ids, tags)
                : fillPolygon<kRanked, 4>(poly, plane, tri, tag, width, height, key, ids, tags);
}

}  // namespace tango::sim::raster
