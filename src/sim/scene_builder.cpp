#include "sim/scene_builder.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tango::sim {

namespace {
constexpr std::array<std::uint8_t, 3> kWhite{255, 255, 255};
}  // namespace

SceneBuilder::SceneBuilder(std::string source) { scene_.source = std::move(source); }

std::uint32_t SceneBuilder::addInstance(const std::string& category, const SurfaceTexture& texture,
                                        const std::string& name) {
  require(!category.empty(), "SceneBuilder::addInstance: empty category (name '{}')", name);
  Instance inst;
  inst.id = static_cast<std::uint32_t>(scene_.instances.size() + 1);
  inst.category = category;
  inst.name = name;
  inst.texture = texture;
  scene_.instances.push_back(std::move(inst));
  return scene_.instances.back().id;
}

void SceneBuilder::requireInstance(std::uint32_t id) const {
  require(id >= 1 && id <= scene_.instances.size(), "SceneBuilder: instance id {} not added (have {})", id,
          scene_.instances.size());
}

const Instance& SceneBuilder::instance(std::uint32_t id) const {
  requireInstance(id);
  return scene_.instances[id - 1];
}

Instance& SceneBuilder::instance(std::uint32_t id) {
  requireInstance(id);
  return scene_.instances[id - 1];
}

std::uint32_t SceneBuilder::addVertex(const Vec3f& p, const std::array<std::uint8_t, 3>& color) {
  require(p.allFinite(), "SceneBuilder: vertex ({}, {}, {}) is not finite", p.x(), p.y(), p.z());
  scene_.vertices.push_back(p);
  colors_.push_back(color);
  return static_cast<std::uint32_t>(scene_.vertices.size() - 1);
}

void SceneBuilder::addBox(std::uint32_t id, const Vec3f& min, const Vec3f& max, BoxFaces faces) {
  requireInstance(id);
  require(min.allFinite() && max.allFinite() && (min.array() < max.array()).all(),
          "SceneBuilder::addBox: min ({}, {}, {}) must be < max ({}, {}, {}) on every axis", min.x(), min.y(),
          min.z(), max.x(), max.y(), max.z());
  // Corner index i + 2j + 4k selects max on x (i), y (j), z (k).
  std::array<std::uint32_t, 8> v{};
  for (int c = 0; c < 8; ++c)
    v[c] = addVertex({(c & 1) ? max.x() : min.x(), (c & 2) ? max.y() : min.y(), (c & 4) ? max.z() : min.z()},
                     kWhite);
  auto quad = [&](int a, int b, int c, int d) {
    scene_.triangles.push_back({v[a], v[b], v[c]});
    scene_.triangles.push_back({v[a], v[c], v[d]});
    scene_.triangle_instance.push_back(id);
    scene_.triangle_instance.push_back(id);
  };
  quad(1, 3, 7, 5);  // +x
  quad(0, 4, 6, 2);  // -x
  quad(2, 6, 7, 3);  // +y
  if (faces == BoxFaces::kAll) quad(0, 1, 5, 4);  // -y
  quad(4, 5, 7, 6);  // +z
  quad(0, 2, 3, 1);  // -z
}

void SceneBuilder::addQuad(std::uint32_t id, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d) {
  requireInstance(id);
  const std::uint32_t ia = addVertex(a, kWhite), ib = addVertex(b, kWhite), ic = addVertex(c, kWhite),
                      idd = addVertex(d, kWhite);
  scene_.triangles.push_back({ia, ib, ic});
  scene_.triangles.push_back({ia, ic, idd});
  scene_.triangle_instance.push_back(id);
  scene_.triangle_instance.push_back(id);
}

void SceneBuilder::addHorizontalQuad(std::uint32_t id, float x0, float z0, float x1, float z1, float y,
                                     bool facing_up) {
  require(x0 < x1 && z0 < z1, "SceneBuilder::addHorizontalQuad: [{}, {}] x [{}, {}] is empty", x0, x1, z0, z1);
  if (facing_up)
    addQuad(id, {x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0});
  else
    addQuad(id, {x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1});
}

void SceneBuilder::addTriangle(std::uint32_t id, const Vec3f& a, const Vec3f& b, const Vec3f& c,
                               const std::optional<std::array<std::array<std::uint8_t, 3>, 3>>& colors) {
  requireInstance(id);
  const auto col = [&](int i) { return colors ? (*colors)[i] : kWhite; };
  const std::uint32_t ia = addVertex(a, col(0)), ib = addVertex(b, col(1)), ic = addVertex(c, col(2));
  if (colors) has_colors_ = true;
  scene_.triangles.push_back({ia, ib, ic});
  scene_.triangle_instance.push_back(id);
}

void SceneBuilder::addWall(std::uint32_t id, const Vec2f& from, const Vec2f& to, double thickness_m,
                           double height_m, const std::vector<WallOpening>& openings, double base_m) {
  requireInstance(id);
  const bool along_x = from.y() == to.y();
  require(along_x || from.x() == to.x(), "SceneBuilder::addWall: ({}, {}) -> ({}, {}) is not axis-aligned",
          from.x(), from.y(), to.x(), to.y());
  const double length = along_x ? std::abs(to.x() - from.x()) : std::abs(to.y() - from.y());
  require(length > 0 && thickness_m > 0 && height_m > 0 && std::isfinite(base_m),
          "SceneBuilder::addWall: length {}, thickness {}, height {}: expected > 0", length, thickness_m, height_m);
  std::vector<WallOpening> holes = openings;
  std::sort(holes.begin(), holes.end(), [](const WallOpening& a, const WallOpening& b) { return a.start_m < b.start_m; });
  double prev_end = 0.0;
  for (const auto& h : holes) {
    require(h.start_m >= prev_end && h.start_m < h.end_m && h.end_m <= length && h.bottom_m >= 0 &&
                h.bottom_m < h.top_m && h.top_m <= height_m,
            "SceneBuilder::addWall: opening [{}, {}] x [{}, {}] must lie inside the {} x {} m wall without overlap",
            h.start_m, h.end_m, h.bottom_m, h.top_m, length, height_m);
    prev_end = h.end_m;
  }
  // Wall coordinate s (along) -> world box.
  const double sign = along_x ? (to.x() > from.x() ? 1.0 : -1.0) : (to.y() > from.y() ? 1.0 : -1.0);
  const double origin = along_x ? from.x() : from.y();
  const double across = along_x ? from.y() : from.x();
  auto piece = [&](double s0, double s1, double y0, double y1) {
    if (s1 - s0 < 1e-6 || y1 - y0 < 1e-6) return;
    const double a = origin + sign * s0, b = origin + sign * s1;
    const float lo = static_cast<float>(std::min(a, b)), hi = static_cast<float>(std::max(a, b));
    const float c0 = static_cast<float>(across - thickness_m / 2), c1 = static_cast<float>(across + thickness_m / 2);
    const float fy0 = static_cast<float>(base_m + y0), fy1 = static_cast<float>(base_m + y1);
    const BoxFaces faces = y0 == 0.0 ? BoxFaces::kNoBottom : BoxFaces::kAll;
    if (along_x)
      addBox(id, {lo, fy0, c0}, {hi, fy1, c1}, faces);
    else
      addBox(id, {c0, fy0, lo}, {c1, fy1, hi}, faces);
  };
  double s = 0.0;
  for (const auto& h : holes) {
    piece(s, h.start_m, 0.0, height_m);
    piece(h.start_m, h.end_m, 0.0, h.bottom_m);
    piece(h.start_m, h.end_m, h.top_m, height_m);
    s = h.end_m;
  }
  piece(s, length, 0.0, height_m);
}

Scene SceneBuilder::build() {
  if (has_colors_) scene_.vertex_colors = colors_;
  scene_.updateBounds();
  scene_.validate();
  Scene out = std::move(scene_);
  scene_ = Scene{};
  colors_.clear();
  has_colors_ = false;
  return out;
}

}  // namespace tango::sim
