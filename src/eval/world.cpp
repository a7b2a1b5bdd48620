#include "eval/world.hpp"

namespace tango::eval {

World::World(sim::Scene scene_in, const sim::NavMeshConfig& navmesh_config, const sim::RenderConfig& render)
    : scene(std::move(scene_in)),
      navmesh(sim::NavMesh::build(scene, navmesh_config)),
      renderer(scene, render),
      categories(sim::instanceCategories(scene)) {}

std::shared_ptr<const World> loadWorld(const sim::Episode& episode, const sim::RenderConfig& render) {
  return std::make_shared<const World>(sim::loadScene(episode.scene), episode.navmesh, render);
}

}  // namespace tango::eval
