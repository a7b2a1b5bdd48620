#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tango::sim {

const Instance* Scene::instance(std::uint32_t id) const {
  auto it = std::lower_bound(instances.begin(), instances.end(), id,
                             [](const Instance& inst, std::uint32_t v) { return inst.id < v; });
  return (it != instances.end() && it->id == id) ? &*it : nullptr;
}

std::vector<std::uint32_t> Scene::instancesOfCategories(const std::vector<std::string>& categories) const {
  std::vector<std::uint32_t> ids;
  for (const auto& inst : instances)
    if (std::find(categories.begin(), categories.end(), inst.category) != categories.end()) ids.push_back(inst.id);
  return ids;
}

Eigen::AlignedBox3f Scene::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

void Scene::updateBounds() {
  for (auto& inst : instances) inst.bounds.setEmpty();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    auto it = std::lower_bound(instances.begin(), instances.end(), triangle_instance[t],
                               [](const Instance& inst, std::uint32_t v) { return inst.id < v; });
    if (it == instances.end() || it->id != triangle_instance[t]) continue;
    for (auto vi : triangles[t]) it->bounds.extend(vertices[vi]);
  }
}

namespace {
struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    bytes(&n, sizeof n);
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) { vec(std::vector<char>(s.begin(), s.end())); }
};
}  // namespace

std::uint64_t Scene::fingerprint() const {
  Fnv1a f;
  f.vec(vertices);
  f.vec(triangles);
  f.vec(triangle_instance);
  f.vec(vertex_colors);
  f.vec(vertex_uvs);
  for (const Instance& inst : instances) {
    f.bytes(&inst.id, sizeof inst.id);
    f.str(inst.category);
    const SurfaceTexture& t = inst.texture;
    const auto kind = static_cast<std::uint8_t>(t.kind);
    f.bytes(&kind, 1);
    f.bytes(t.base.data(), 3);
    f.bytes(t.accent.data(), 3);
    f.bytes(&t.scale_m, sizeof t.scale_m);
    f.bytes(&t.seed, sizeof t.seed);
    f.bytes(&t.image, sizeof t.image);
  }
  for (const cv::Mat& image : texture_images) {
    const cv::Mat c = image.isContinuous() ? image : image.clone();
    f.bytes(c.data, c.total() * c.elemSize());
  }
  return f.h;
}

void Scene::validate() const {
  require(!triangles.empty(), "scene '{}' has no triangles", source);
  require(triangle_instance.size() == triangles.size(), "scene '{}': {} triangle instance ids for {} triangles", source,
          triangle_instance.size(), triangles.size());
  for (const auto& v : vertices)
    require(v.allFinite(), "scene '{}': vertex ({}, {}, {}) is not finite", source, v.x(), v.y(), v.z());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (auto vi : triangles[t])
      require(vi < vertices.size(), "scene '{}': triangle {} references vertex {} of {}", source, t, vi,
              vertices.size());
  for (std::size_t i = 0; i < instances.size(); ++i) {
    require(instances[i].id != 0, "scene '{}': instance '{}' has id 0 (reserved for 'none')", source,
            instances[i].name);
    require(i == 0 || instances[i - 1].id < instances[i].id, "scene '{}': instance ids not sorted/unique at id {}",
            source, instances[i].id);
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
    require(instance(triangle_instance[t]) != nullptr, "scene '{}': triangle {} names unknown instance {}", source, t,
            triangle_instance[t]);
  require(vertex_colors.empty() || vertex_colors.size() == vertices.size(),
          "scene '{}': {} vertex colours for {} vertices", source, vertex_colors.size(), vertices.size());
  require(vertex_uvs.empty() || vertex_uvs.size() == vertices.size(), "scene '{}': {} uvs for {} vertices", source,
          vertex_uvs.size(), vertices.size());
  for (const auto& inst : instances)
    if (inst.texture.kind == SurfaceTexture::Kind::kImage)
      require(inst.texture.image >= 0 && inst.texture.image < static_cast<int>(texture_images.size()) &&
                  !vertex_uvs.empty(),
              "scene '{}': instance {} uses texture image {} of {} (uvs: {})", source, inst.id, inst.texture.image,
              texture_images.size(), vertex_uvs.size());
}

const std::vector<std::string>& traversableCategories() {
  // ORN main.py list (spec §3.6); ceilings are not traversable here.
  static const std::vector<std::string> k{"floor",  "flooring",     "floor mat", "floor vent", "carpet", "mat",
                                          "rug",    "doormat",      "shower floor", "pavement", "ground", "tiles"};
  return k;
}

const std::vector<std::string>& badGoalCategories() {
  static const std::vector<std::string> k{"ceiling", "ceiling lower"};
  return k;
}

const std::vector<std::string>& goalCategories() {
  static const std::vector<std::string> k{"chair", "sofa", "bed", "toilet", "tv_monitor", "plant", "table"};
  return k;
}

}  // namespace tango::sim
