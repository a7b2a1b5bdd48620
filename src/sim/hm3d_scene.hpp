#pragma once
// HM3D scenes (Habitat-Matterport 3D v0.2) as one Scene: the textured render mesh
// `<id>.glb` (HM3D's plain-glb release; the `.basis.glb` files are an error naming it)
// with the instances of its semantic annotation (`<id>.semantic.glb` + `<id>.semantic.txt`,
// hm3d_semantic.hpp). The two meshes are triangulated differently, so every render
// triangle takes the semantic id of the semantic surface nearest to its centroid
// (sim/surface_transfer.hpp), within mesh_import.semantic_max_distance_m; farther
// triangles take the table's 'unknown' id (largest id + 1). Instance ids are the table's
// ids (habitat's semantic sensor values, which the reference episodes name), categories
// categoryFromName of the table's raw names (HM3D's names mapped onto tango's vocabulary,
// e.g. "couch" -> "sofa", "tv" -> "tv_monitor"; unmapped names kept, lowercased).
// Geometry, uvs, vertex colours and texture images are the render mesh's, in its frame
// (HM3D's glb is habitat's world frame: y up), each triangle sampling its own part's image
// (Scene::triangle_texture).
#include <filesystem>

#include "sim/mesh_import.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

// tango::Error naming the file as importMesh and importHm3dSemantic do.
Scene importHm3dScene(const std::filesystem::path& render_mesh, const std::filesystem::path& semantic_mesh,
                      const std::filesystem::path& semantic_txt, const MeshImportOptions& options = {});

}  // namespace tango::sim
