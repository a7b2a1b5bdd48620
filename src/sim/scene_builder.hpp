#pragma once
// Builds a Scene from simple parts: axis-aligned boxes, horizontal quads, wall segments
// with openings and raw triangles, each owned by an instance. Used by the procedural
// house generator and by tests that need a scene with known geometry.
//
// Every face is wound counter-clockwise seen from outside (its front), so boxes face
// outwards, floor quads face up and ceiling quads face down; the renderer culls back
// faces by default. Ids are assigned 1, 2, 3, ... in the order of addInstance.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace tango::sim {

// A hole in a wall, in wall coordinates: metres along the wall from its start point and
// metres above its base (a door: bottom_m = 0).
struct WallOpening {
  double start_m = 0.0;
  double end_m = 0.0;
  double bottom_m = 0.0;
  double top_m = 2.1;
};

// Which faces of a box to emit (a box standing on the floor needs no bottom).
enum class BoxFaces : std::uint8_t { kAll, kNoBottom };

class SceneBuilder {
 public:
  explicit SceneBuilder(std::string source = "");

  // Adds an instance and returns its id. tango::Error if category is empty.
  std::uint32_t addInstance(const std::string& category, const SurfaceTexture& texture = {},
                            const std::string& name = "");

  // Box [min, max] (world metres, min < max on every axis), faces pointing outwards.
  void addBox(std::uint32_t id, const Vec3f& min, const Vec3f& max, BoxFaces faces = BoxFaces::kAll);
  // Rectangle [x0, x1] × [z0, z1] at height y, front facing up (+y) or down (-y).
  void addHorizontalQuad(std::uint32_t id, float x0, float z0, float x1, float z1, float y, bool facing_up);
  // Planar quad a-b-c-d, counter-clockwise seen from its front.
  void addQuad(std::uint32_t id, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d);
  // Triangle a-b-c, counter-clockwise seen from its front; optional RGB per vertex
  // (the scene then carries vertex colours; vertices without colour get white).
  void addTriangle(std::uint32_t id, const Vec3f& a, const Vec3f& b, const Vec3f& c,
                   const std::optional<std::array<std::array<std::uint8_t, 3>, 3>>& colors = std::nullopt);

  // Axis-aligned wall from (x, z) = `from` to `to` (equal x or equal z), `thickness_m`
  // centred on that line, from y = base_m to base_m + height_m, with rectangular
  // openings (doors, windows) cut through it. tango::Error on a diagonal or empty wall,
  // or an opening outside the wall.
  void addWall(std::uint32_t id, const Vec2f& from, const Vec2f& to, double thickness_m, double height_m,
               const std::vector<WallOpening>& openings = {}, double base_m = 0.0);

  std::size_t instanceCount() const { return scene_.instances.size(); }
  const Instance& instance(std::uint32_t id) const;
  Instance& instance(std::uint32_t id);

  // Finishes the scene: computes instance bounds, validates (tango::Error), and leaves
  // the builder empty.
  Scene build();

 private:
  std::uint32_t addVertex(const Vec3f& p, const std::array<std::uint8_t, 3>& color);
  void requireInstance(std::uint32_t id) const;

  Scene scene_;
  std::vector<std::array<std::uint8_t, 3>> colors_;  // per vertex, always kept
  bool has_colors_ = false;
};

}  // namespace tango::sim
