#pragma once
// Finding scenes on disk for `tango dataset make --scenes` and the episode importers.
//
// A path is a mesh file (glb, gltf, obj, ply, dae) or a folder searched recursively.
// Every mesh file is a scene named after its file stem, except:
//  - HM3D layouts: `<id>.semantic.glb` and `<id>.semantic.txt` join the render mesh
//    `<id>.glb` of the same id (the three may sit in different folders or release trees,
//    e.g. hm3d-val-glb-v0.2/ and hm3d-val-semantic-annots-v0.2/); the scene is named <id>.
//    HM3D's `<split>/<nnnnn-id>/` folders need nothing special.
//  - `<id>.basis.glb` is skipped when a plain `<id>.glb` exists; alone it is kept (and
//    fails to load with the Basis Universal error, so the scene is reported by name).
// Other files (textures, navmeshes, side files) are ignored.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/episode.hpp"

namespace tango::sim {

struct SceneFiles {
  std::string name;                      // HM3D id or file stem; unique among the scenes found
  std::filesystem::path mesh;            // the render mesh
  std::filesystem::path semantic_mesh;   // HM3D: <id>.semantic.glb ("" for plain meshes)
  std::filesystem::path semantic_table;  // HM3D: <id>.semantic.txt

  bool isHm3d() const { return !semantic_mesh.empty(); }
  // A SceneRef (kind kMesh or kHm3d, fingerprint 0) whose paths are relative to `root`.
  SceneRef ref(const std::filesystem::path& root, const MeshImportOptions& import) const;
};

// The scenes under `paths`, sorted by name. Two meshes with one stem in different folders
// are named "<folder>_<stem>". tango::Error naming the path if one does not exist, if it
// holds no mesh, if a semantic mesh has no table or no render mesh (or the reverse), or if
// two scenes still share a name.
std::vector<SceneFiles> findScenes(const std::vector<std::filesystem::path>& paths);

// The deepest folder holding every scene file (the default scenes root).
std::filesystem::path commonSceneRoot(const std::vector<SceneFiles>& scenes);

}  // namespace tango::sim
