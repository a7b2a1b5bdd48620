#include "sim/episode.hpp"

namespace tango::sim {

// Separate from episode.cpp so the pure episode code does not pull in the generator and assimp.
Scene loadScene(const SceneRef& ref) {
  if (ref.kind == SceneRef::Kind::kHouse) return generateHouse(ref.house_seed, ref.house);
  return importMesh(ref.mesh_path, ref.mesh_import);
}

}  // namespace tango::sim
