#pragma once
// A small hand-built house for the episode, dataset and top-down map tests.
#include <cstdint>

#include "sim/scene_builder.hpp"

namespace tango::test {

// Three 4×4 m rooms in a row along +x with doors at alternating ends, so that paths
// between the outer rooms are 8-14 m long; goal-category furniture in every room.
inline sim::Scene threeRoomHouse(bool with_goals = true) {
  sim::SceneBuilder b("test three rooms");
  sim::SurfaceTexture tex;
  const auto floor = b.addInstance("floor", tex);
  tex.seed = 1;
  const auto wall = b.addInstance("wall", tex);
  const auto ceiling = b.addInstance("ceiling", tex);
  b.addHorizontalQuad(floor, 0, 0, 12, 4, 0, true);
  b.addHorizontalQuad(ceiling, 0, 0, 12, 4, 2.5f, false);
  b.addWall(wall, {0, 0}, {12, 0}, 0.1, 2.5);
  b.addWall(wall, {0, 4}, {12, 4}, 0.1, 2.5);
  b.addWall(wall, {0, 0}, {0, 4}, 0.1, 2.5);
  b.addWall(wall, {12, 0}, {12, 4}, 0.1, 2.5);
  b.addWall(wall, {4, 0}, {4, 4}, 0.1, 2.5, {sim::WallOpening{2.9, 3.9, 0.0, 2.1}});
  b.addWall(wall, {8, 0}, {8, 4}, 0.1, 2.5, {sim::WallOpening{0.1, 1.1, 0.0, 2.1}});
  auto furniture = [&](const char* category, Vec3f lo, Vec3f hi, std::uint32_t seed) {
    sim::SurfaceTexture t;
    t.kind = sim::SurfaceTexture::Kind::kStripes;
    t.base = {static_cast<std::uint8_t>(60 + 40 * seed), 120, 200};
    t.seed = seed;
    b.addBox(b.addInstance(category, t), lo, hi, sim::BoxFaces::kNoBottom);
  };
  if (with_goals) {
    furniture("chair", {10.6f, 0, 2.9f}, {11.1f, 0.9f, 3.4f}, 2);
    furniture("plant", {0.6f, 0, 0.6f}, {1.0f, 1.1f, 1.0f}, 3);
    furniture("sofa", {10.2f, 0, 0.3f}, {11.7f, 0.8f, 1.0f}, 4);
    furniture("bed", {0.3f, 0, 2.2f}, {2.0f, 0.6f, 3.8f}, 5);
  }
  furniture("table", {5.5f, 0, 1.6f}, {6.5f, 0.75f, 2.4f}, 6);
  furniture("cabinet", {4.2f, 0, 0.2f}, {5.0f, 1.2f, 0.6f}, 7);
  return b.build();
}

}  // namespace tango::test
