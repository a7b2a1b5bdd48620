#pragma once
// Internal to sim: a mesh file flattened by assimp into plain parts (one per mesh of
// each node), already in world metres, y up. importMesh and importHm3dSemantic build
// Scenes from it; no assimp type appears here.
#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "sim/mesh_import.hpp"
#include "sim/scene.hpp"

namespace tango::sim::detail {

struct MeshPart {
  std::string node_name;                               // "" if the node has none
  std::string mesh_name;                               // "" if the mesh has none
  std::vector<Vec3f> positions;                        // world metres, y up
  std::vector<std::array<std::uint32_t, 3>> triangles; // indices into positions
  std::vector<std::array<std::uint8_t, 3>> colors;     // RGB per vertex; empty if the file has none
  std::vector<Vec2f> uvs;                              // per vertex; empty unless texture >= 0
  std::array<std::uint8_t, 3> diffuse{200, 200, 200};  // material colour, RGB
  int texture = -1;                                    // index into LoadedMesh::textures
};

struct LoadedMesh {
  std::vector<MeshPart> parts;   // depth-first node order, then mesh order within a node
  std::vector<cv::Mat> textures; // CV_8UC3 RGB, each image once
};

// tango::Error naming the file on a missing file, an unsupported extension, an
// assimp failure (corrupt, truncated) or a non-triangle face with triangulate off.
// Does not check for emptiness (callers do, with their own wording).
LoadedMesh loadMeshFile(const std::filesystem::path& file, const MeshImportOptions& options);

// ASCII lowercase of a string, of a file's extension (with the dot).
std::string lowercase(std::string s);
std::string lowercaseExtension(const std::filesystem::path& file);

// Appends the parts' geometry to `scene` in part order (parts without triangles skipped),
// with vertex colours (the part's own, else its material colour) when any part is
// untextured and uvs (zeros for untextured parts) when any part is textured. Returns the
// part index of every appended triangle. Textures are the caller's (mesh.textures).
std::vector<std::uint32_t> appendMeshGeometry(Scene& scene, const LoadedMesh& mesh);

}  // namespace tango::sim::detail
