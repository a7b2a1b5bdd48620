#pragma once
// Small hand-built scenes for the navmesh and agent tests: floor quads and boxes with
// outward-facing triangles (Recast treats a triangle as floor when its normal
// (v1-v0)×(v2-v0) points up).
#include <cstdint>

#include "sim/scene.hpp"

namespace tango::test {

// Appends quad a-b-c-d as two triangles, flipped if needed so the normal points along `outward`.
inline void addQuad(sim::Scene& scene, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d,
                    const Vec3f& outward, std::uint32_t instance) {
  const auto base = static_cast<std::uint32_t>(scene.vertices.size());
  scene.vertices.insert(scene.vertices.end(), {a, b, c, d});
  const bool flip = (b - a).cross(c - a).dot(outward) < 0.0f;
  const std::uint32_t i1 = flip ? 2 : 1, i2 = flip ? 1 : 2, i3 = flip ? 3 : 2, i4 = flip ? 2 : 3;
  scene.triangles.push_back({base, base + i1, base + i2});
  scene.triangles.push_back({base, base + i3, base + i4});
  scene.triangle_instance.insert(scene.triangle_instance.end(), 2, instance);
}

// Horizontal floor rectangle [x0,x1]×[z0,z1] at height y, facing up.
inline void addFloor(sim::Scene& scene, float x0, float z0, float x1, float z1, float y, std::uint32_t instance) {
  addQuad(scene, {x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, Vec3f::UnitY(), instance);
}

// Closed axis-aligned box, all faces outward.
inline void addBox(sim::Scene& scene, const Vec3f& lo, const Vec3f& hi, std::uint32_t instance) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Vec3f corner[4];
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side ? hi[axis] : lo[axis];
        corner[k][u] = (k == 1 || k == 2) ? hi[u] : lo[u];
        corner[k][v] = (k >= 2) ? hi[v] : lo[v];
      }
      Vec3f outward = Vec3f::Zero();
      outward[axis] = side ? 1.0f : -1.0f;
      addQuad(scene, corner[0], corner[1], corner[2], corner[3], outward, instance);
    }
  }
}

// Instances 1 (floor) and 2 (wall) for the scenes below.
inline void addInstances(sim::Scene& scene) {
  sim::Instance floor;
  floor.id = 1;
  floor.category = "floor";
  sim::Instance wall;
  wall.id = 2;
  wall.category = "wall";
  scene.instances = {floor, wall};
  scene.updateBounds();
}

// 10×10 m floor [-5,5]², a 0.2 m thick, 2.5 m high wall along z = 0 from x = -5 to
// x = 3, leaving a 2 m gap at the +x end.
inline sim::Scene wallScene() {
  sim::Scene scene;
  scene.source = "test wall scene";
  addFloor(scene, -5, -5, 5, 5, 0, 1);
  addBox(scene, {-5.0f, 0.0f, -0.1f}, {3.0f, 2.5f, 0.1f}, 2);
  addInstances(scene);
  return scene;
}

// Two 4×10 m floors, x in [-5,-1] and [1,5], with nothing between them.
inline sim::Scene twoFloorScene() {
  sim::Scene scene;
  scene.source = "test two floors";
  addFloor(scene, -5, -5, -1, 5, 0, 1);
  addFloor(scene, 1, -5, 5, 5, 0, 1);
  addInstances(scene);
  return scene;
}

}  // namespace tango::test
