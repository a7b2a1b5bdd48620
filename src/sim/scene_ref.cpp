#include "sim/episode.hpp"

#include "core/error.hpp"
#include "sim/hm3d_scene.hpp"

namespace tango::sim {

// Separate from episode.cpp so the pure episode code does not pull in the generator and assimp.
Scene loadScene(const SceneRef& ref) {
  Scene scene = ref.kind == SceneRef::Kind::kHouse ? generateHouse(ref.house_seed, ref.house)
                : ref.kind == SceneRef::Kind::kMesh
                    ? importMesh(ref.mesh_path, ref.mesh_import)
                    : importHm3dScene(ref.mesh_path, ref.semantic_mesh_path, ref.semantic_table_path, ref.mesh_import);
  if (ref.fingerprint != 0) {
    const std::uint64_t now = scene.fingerprint();
    require(now == ref.fingerprint,
            "{}: the scene differs from the one the dataset was made from (fingerprint {:016x}, now {:016x}): the "
            "house generator or the mesh file changed since; remake the dataset (tango dataset make)",
            ref.describe(), ref.fingerprint, now);
  }
  return scene;
}

}  // namespace tango::sim
