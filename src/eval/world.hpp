#pragma once
// The simulated world of one scene: geometry, navmesh and renderer, built once and
// shared (read-only, thread-safe queries) by every episode and run in that scene.
#include <memory>

#include "core/categories.hpp"
#include "sim/episode.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace tango::eval {

struct World {
  sim::Scene scene;
  sim::NavMesh navmesh;
  sim::Renderer renderer;  // references `scene`: World never moves (held by pointer)
  InstanceCategories categories;  // the scene's instance id → category (gt back-ends)

  World(sim::Scene scene_in, const sim::NavMeshConfig& navmesh_config, const sim::RenderConfig& render);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
};

// The world of an episode's scene (regenerated house or imported mesh, its navmesh).
std::shared_ptr<const World> loadWorld(const sim::Episode& episode, const sim::RenderConfig& render);

}  // namespace tango::eval
