#include "sim/surface_transfer.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tango::sim {
namespace {

float segmentDistance2(const Vec3f& p, const Vec3f& a, const Vec3f& b) {
  const Vec3f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).squaredNorm();
}

// A uniform grid over triangle boxes: cell -> the triangles whose box meets it.
class TriangleGrid {
 public:
  TriangleGrid(const Scene& scene, float cell_m) : scene_(scene), cell_(cell_m) {
    const Eigen::AlignedBox3f box = scene.bounds();
    origin_ = box.min() - Vec3f::Constant(cell_m);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      Eigen::AlignedBox3f tb;
      for (auto v : scene.triangles[t]) tb.extend(scene.vertices[v]);
      const auto lo = cellOf(tb.min()), hi = cellOf(tb.max());
      for (int x = lo[0]; x <= hi[0]; ++x)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int z = lo[2]; z <= hi[2]; ++z) entries.emplace_back(key(x, y, z), static_cast<std::uint32_t>(t));
    }
    tbb::parallel_sort(entries.begin(), entries.end());
    triangles_.reserve(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (i == 0 || entries[i].first != entries[i - 1].first) {
        keys_.push_back(entries[i].first);
        starts_.push_back(static_cast<std::uint32_t>(triangles_.size()));
      }
      triangles_.push_back(entries[i].second);
    }
    starts_.push_back(static_cast<std::uint32_t>(triangles_.size()));
  }

  std::array<int, 3> cellOf(const Vec3f& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - origin_[k]) / cell_)), 0, kMaxCell);
    return c;
  }

  // Nearest triangle to p within max_d2 (squared); updates best_d2 / best (lower index on ties).
  void scanCell(int x, int y, int z, const Vec3f& p, float& best_d2, std::int64_t& best) const {
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), key(x, y, z));
    if (it == keys_.end() || *it != key(x, y, z)) return;
    const auto i = static_cast<std::size_t>(it - keys_.begin());
    for (std::uint32_t k = starts_[i]; k < starts_[i + 1]; ++k) {
      const std::uint32_t t = triangles_[k];
      const auto& tri = scene_.triangles[t];
      const float d2 = pointTriangleDistance2(p, scene_.vertices[tri[0]], scene_.vertices[tri[1]], scene_.vertices[tri[2]]);
      if (d2 < best_d2 || (d2 == best_d2 && (best < 0 || t < best))) {
        best_d2 = d2;
        best = t;
      }
    }
  }

  // Index of the nearest triangle within max_d, or -1.
  std::int64_t nearest(const Vec3f& p, float max_d) const {
    float best_d2 = max_d * max_d;
    std::int64_t best = -1;
    const auto c = cellOf(p);
    scanCell(c[0], c[1], c[2], p, best_d2, best);
    // Done if the ball of the best distance lies inside p's cell: any nearer triangle meets that cell.
    float margin = std::numeric_limits<float>::max();
    for (int k = 0; k < 3; ++k) {
      const float lo = origin_[k] + static_cast<float>(c[k]) * cell_;
      margin = std::min({margin, p[k] - lo, lo + cell_ - p[k]});
    }
    if (best >= 0 && best_d2 <= margin * margin) return best;
    const float r = std::sqrt(best_d2);
    const auto lo = cellOf(p - Vec3f::Constant(r)), hi = cellOf(p + Vec3f::Constant(r));
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z)
          if (x != c[0] || y != c[1] || z != c[2]) scanCell(x, y, z, p, best_d2, best);
    return best;
  }

 private:
  static constexpr int kMaxCell = (1 << 21) - 1;
  static std::uint64_t key(int x, int y, int z) {
    return (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) | static_cast<std::uint64_t>(z);
  }
  const Scene& scene_;
  float cell_;
  Vec3f origin_;
  std::vector<std::uint64_t> keys_;     // sorted, unique
  std::vector<std::uint32_t> starts_;   // per key: first entry in triangles_, then the end
  std::vector<std::uint32_t> triangles_;
};

}  // namespace

float pointTriangleDistance2(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  // Which Voronoi region of the triangle p projects into: a vertex, an edge or the face.
  const Vec3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return ap.squaredNorm();
  const Vec3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0f && d4 <= d3) return bp.squaredNorm();
  const Vec3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0f && d5 <= d6) return cp.squaredNorm();
  const float vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (!(va + vb + vc > 0.0f))  // degenerate (collinear) triangle
    return std::min({segmentDistance2(p, a, b), segmentDistance2(p, b, c), segmentDistance2(p, c, a)});
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return segmentDistance2(p, a, b);
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return segmentDistance2(p, a, c);
  if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) return segmentDistance2(p, b, c);
  const float inv = 1.0f / (va + vb + vc);
  return (a + ab * (vb * inv) + ac * (vc * inv) - p).squaredNorm();
}

std::vector<std::uint32_t> nearestSurfaceInstances(const Scene& labelled, const std::vector<Vec3f>& points,
                                                   double max_distance_m, std::uint32_t none) {
  require(std::isfinite(max_distance_m) && max_distance_m > 0.0,
          "nearest surface: max distance {} m: expected finite and > 0", max_distance_m);
  for (std::size_t i = 0; i < points.size(); ++i)
    require(points[i].allFinite(), "nearest surface: point {} is not finite", i);
  std::vector<std::uint32_t> out(points.size(), none);
  if (labelled.triangles.empty() || points.empty()) return out;
  const auto max_d = static_cast<float>(max_distance_m);
  // Cells about the size of the triangles (at least the search radius), so a triangle
  // meets a few cells and a cell holds a few triangles.
  double extent_sum = 0.0;
  for (const auto& t : labelled.triangles) {
    Eigen::AlignedBox3f b;
    for (auto v : t) b.extend(labelled.vertices[v]);
    extent_sum += b.sizes().maxCoeff();
  }
  const float cell = std::max(max_d, static_cast<float>(2.0 * extent_sum / static_cast<double>(labelled.triangles.size())));
  const TriangleGrid grid(labelled, cell);
  tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
    const std::int64_t t = grid.nearest(points[i], max_d);
    if (t >= 0) out[i] = labelled.triangle_instance[static_cast<std::size_t>(t)];
  });
  return out;
}

}  // namespace tango::sim
