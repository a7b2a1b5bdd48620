#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/hash.hpp"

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
// Length-prefixed, so that moving bytes from one array to the next changes the hash.
void addSized(Fnv1a64& f, const void* data, std::size_t n, std::size_t element_size) {
  const std::uint64_t count = n;
  f.add(&count, sizeof count).add(data, n * element_size);
}
template <class T>
void addVector(Fnv1a64& f, const std::vector<T>& v) {
  addSized(f, v.data(), v.size(), sizeof(T));
}
}  // namespace

std::uint64_t Scene::fingerprint() const {
  Fnv1a64 f;
  addVector(f, vertices);
  addVector(f, triangles);
  addVector(f, triangle_instance);
  addVector(f, vertex_colors);
  addVector(f, vertex_uvs);
  for (const Instance& inst : instances) {
    f.add(&inst.id, sizeof inst.id);
    addSized(f, inst.category.data(), inst.category.size(), 1);
    const SurfaceTexture& t = inst.texture;
    const auto kind = static_cast<std::uint8_t>(t.kind);
    f.add(&kind, 1).add(t.base.data(), 3).add(t.accent.data(), 3);
    f.add(&t.scale_m, sizeof t.scale_m).add(&t.seed, sizeof t.seed).add(&t.image, sizeof t.image);
  }
  for (const cv::Mat& image : texture_images) {
    const cv::Mat c = image.isContinuous() ? image : image.clone();
    f.add(c.data, c.total() * c.elemSize());
  }
  // Only when present, so that scenes without it keep the fingerprints datasets recorded.
  if (!triangle_texture.empty()) addVector(f, triangle_texture);
  return f.value();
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
  require(triangle_texture.empty() || triangle_texture.size() == triangles.size(),
          "scene '{}': {} triangle textures for {} triangles", source, triangle_texture.size(), triangles.size());
  for (std::size_t t = 0; t < triangle_texture.size(); ++t)
    require(triangle_texture[t] >= -1 && triangle_texture[t] < static_cast<int>(texture_images.size()) &&
                (triangle_texture[t] < 0 || !vertex_uvs.empty()),
            "scene '{}': triangle {} uses texture image {} of {} (uvs: {})", source, t, triangle_texture[t],
            texture_images.size(), vertex_uvs.size());
  for (const auto& inst : instances)
    if (inst.texture.kind == SurfaceTexture::Kind::kImage)
      require(inst.texture.image >= 0 && inst.texture.image < static_cast<int>(texture_images.size()) &&
                  !vertex_uvs.empty(),
              "scene '{}': instance {} uses texture image {} of {} (uvs: {})", source, inst.id, inst.texture.image,
              texture_images.size(), vertex_uvs.size());
}

const std::vector<std::string>& traversableCategories() {
  // ORN main.py list (docs/reference.md §3.6); ceilings are not traversable here.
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
