#include "sim/scene_subdivide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tango::sim {
namespace {

int splitsOf(const Scene& s, std::size_t t, double max_edge) {
  const auto& tri = s.triangles[t];
  const Vec3f a = s.vertices[tri[0]], b = s.vertices[tri[1]], c = s.vertices[tri[2]];
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return std::max(1, static_cast<int>(std::ceil(longest / max_edge - 1e-9)));
}

std::size_t countAfter(const Scene& s, double max_edge) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto k = static_cast<std::size_t>(splitsOf(s, t, max_edge));
    n += k * k;
  }
  return n;
}

}  // namespace

Scene subdivideScene(const Scene& s, double max_edge_m) {
  require(std::isfinite(max_edge_m) && max_edge_m > 0.0, "subdivideScene: max edge {} m: expected > 0", max_edge_m);
  require(countAfter(s, max_edge_m) < (std::size_t{1} << 31), "subdivideScene: max edge {} m gives over 2^31 triangles",
          max_edge_m);
  Scene out;
  out.instances = s.instances;
  out.texture_images = s.texture_images;
  out.source = s.source + " (subdivided)";
  const bool colors = !s.vertex_colors.empty(), uvs = !s.vertex_uvs.empty();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    const int n = splitsOf(s, t, max_edge_m);
    // Grid points p(i, j) = a + (b - a) i/n + (c - a) j/n for i + j <= n, row by row.
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    std::vector<std::uint32_t> row_start(static_cast<std::size_t>(n) + 2);
    for (int j = 0; j <= n; ++j) {
      row_start[static_cast<std::size_t>(j)] = static_cast<std::uint32_t>(out.vertices.size()) - base;
      for (int i = 0; i + j <= n; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(n), v = static_cast<float>(j) / static_cast<float>(n);
        const float w = 1.0f - u - v;
        out.vertices.push_back(w * s.vertices[tri[0]] + u * s.vertices[tri[1]] + v * s.vertices[tri[2]]);
        if (colors) {
          std::array<std::uint8_t, 3> c{};
          for (int ch = 0; ch < 3; ++ch)
            c[ch] = static_cast<std::uint8_t>(std::lround(w * s.vertex_colors[tri[0]][ch] + u * s.vertex_colors[tri[1]][ch] +
                                                          v * s.vertex_colors[tri[2]][ch]));
          out.vertex_colors.push_back(c);
        }
        if (uvs) out.vertex_uvs.push_back(w * s.vertex_uvs[tri[0]] + u * s.vertex_uvs[tri[1]] + v * s.vertex_uvs[tri[2]]);
      }
    }
    auto at = [&](int i, int j) { return base + row_start[static_cast<std::size_t>(j)] + static_cast<std::uint32_t>(i); };
    auto emit = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
      out.triangles.push_back({x, y, z});  // same winding as the source triangle
      out.triangle_instance.push_back(s.triangle_instance[t]);
      if (!s.triangle_texture.empty()) out.triangle_texture.push_back(s.triangle_texture[t]);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        emit(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) emit(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  out.updateBounds();
  out.validate();
  return out;
}

Scene subdivideToTriangles(const Scene& s, std::size_t triangles) {
  require(!s.triangles.empty(), "subdivideToTriangles: the scene has no triangles");
  if (s.triangles.size() >= triangles) return subdivideScene(s, std::numeric_limits<double>::max());
  const Eigen::AlignedBox3f box = s.bounds();
  double hi = std::max(1e-3, static_cast<double>(box.sizes().maxCoeff())), lo = hi;
  while (countAfter(s, lo) < triangles) lo /= 2.0;  // lo: enough triangles, hi: too few
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (countAfter(s, mid) >= triangles ? lo : hi) = mid;
  }
  return subdivideScene(s, lo);
}

}  // namespace tango::sim
