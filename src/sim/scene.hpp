#pragma once
// A scene: triangle geometry, each triangle owned by one object instance, plus the
// instance table. Procedural houses (house_generator.hpp) and imported meshes
// (mesh_import.hpp) both produce this; the renderer and the navmesh consume it.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/categories.hpp"
#include "core/geometry.hpp"

namespace tango::sim {

// How an instance's surface colour is computed (renderer). Procedural textures are
// functions of the world position, so they are identical from every viewpoint.
struct SurfaceTexture {
  enum class Kind : std::uint8_t { kVertexColor, kImage, kNoise, kStripes, kChecker, kWood, kSpots };
  Kind kind = Kind::kNoise;
  std::array<std::uint8_t, 3> base{160, 160, 160};    // RGB
  std::array<std::uint8_t, 3> accent{90, 90, 90};     // RGB, second colour of the pattern
  float scale_m = 0.2f;                               // pattern period
  std::uint32_t seed = 0;                             // noise seed
  int image = -1;                                     // index into Scene::texture_images (kImage)
};

struct Instance {
  std::uint32_t id = 0;        // >= 1; 0 means "no instance" in instance images
  std::string category;        // HM3D-like vocabulary: floor, rug, wall, chair, ...
  std::string name;            // node/object name from the source (may be empty)
  Eigen::AlignedBox3f bounds;  // world AABB of its triangles
  SurfaceTexture texture;
};

struct Scene {
  std::vector<Vec3f> vertices;                       // world, metres (y up)
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_instance;      // instance id per triangle
  std::vector<Instance> instances;                   // sorted by id, ids unique and >= 1
  // Optional appearance data for imported meshes (empty for procedural houses).
  std::vector<std::array<std::uint8_t, 3>> vertex_colors;  // RGB per vertex
  std::vector<Vec2f> vertex_uvs;                           // per vertex, for kImage textures
  std::vector<cv::Mat> texture_images;                     // CV_8UC3 RGB
  // Optional, per triangle: the texture image it samples (-1: its vertex colours), for
  // instances of kind kImage or kVertexColor whose triangles use different images (a scan
  // whose objects span several texture atlases). Empty: each triangle uses its instance's.
  std::vector<std::int32_t> triangle_texture;
  std::string source;                                      // "house seed 7", a file path, ...

  // Instance by id; nullptr if absent.
  const Instance* instance(std::uint32_t id) const;
  // Ids of instances whose category is in `categories`.
  std::vector<std::uint32_t> instancesOfCategories(const std::vector<std::string>& categories) const;
  Eigen::AlignedBox3f bounds() const;
  // Recomputes every Instance::bounds from its triangles.
  void updateBounds();
  // 64-bit FNV-1a hash of geometry, instance table and appearance: equal for scenes that
  // render and navigate identically. Datasets store it to detect a changed generator or mesh.
  std::uint64_t fingerprint() const;
  // tango::Error if indices are out of range, sizes disagree, values are not finite,
  // an instance id is 0 or duplicated, or a triangle names an unknown instance.
  void validate() const;
};

// Category lists of the reference (docs/reference.md §3.6), kept in core for the robot side.
using tango::badGoalCategories;
using tango::goalCategories;
using tango::traversableCategories;

// The scene's instance id → category table (what gt back-ends need of a scene).
InstanceCategories instanceCategories(const Scene& scene);

}  // namespace tango::sim
