#pragma once
// Scenes from mesh files (glTF/GLB, OBJ, PLY, Collada DAE) through assimp, which stays
// hidden in the .cpp.
//
// Instances: one per mesh node (OBJ object/group, glTF/DAE node), keyed by its name;
// nodes that share a name form one instance. An unnamed node takes its mesh's name,
// else "object_<k>". Ids are 1, 2, ... in depth-first node order of the file, so
// the same file always gives the same ids.
//
// Categories: from the optional JSON side file {"<instance name>": "<category>"}
// (exact name first, then the name without its numeric suffix, lowercased), else
// categoryFromName(name). Generated names ("object_<k>") get "unknown".
//
// Appearance: a part with a diffuse texture (embedded or a file next to the mesh)
// is SurfaceTexture::Kind::kImage with Scene::vertex_uvs, uv (0, 0) = top-left of the
// image (col = u * W, row = v * H). Every other part is Kind::kVertexColor: the
// file's vertex colours where the mesh has them, else its material's diffuse colour
// written to its vertices; texture.base holds the instance's first material colour.
// When an instance's parts use different images (or some none), Scene::triangle_texture
// names each triangle's image. Basis Universal textures (HM3D's *.basis.glb) are an
// error naming HM3D's plain-glb release.
//
// Geometry: node transforms applied, then the up-axis conversion, then unit_scale,
// so vertices are world metres with y up. The result passes Scene::validate() and has
// Instance::bounds set.
//
// Errors (tango::Error naming the file): missing file, unsupported extension,
// unreadable/corrupt/truncated file, no triangles, polygon faces with triangulate
// off, bad side file (not JSON, not an object of strings). assimp parses in a forked
// child process, because on some corrupt files it loops forever, aborts or grows without
// end: a parser crash, a run past parserTimeout() or past max_memory_mb is also a
// tango::Error.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config_key.hpp"
#include "core/enum_names.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

// A mesh file's up axis. Collada files declare theirs and assimp applies it: keep y.
enum class UpAxis {
  kY,  // glTF, OBJ
  kZ,  // rotated to y-up
};
const EnumNames<UpAxis>& enumNames(UpAxis);

struct MeshImportOptions {
  double unit_scale = 1.0;              // metres per file unit
  UpAxis up_axis = UpAxis::kY;          // the file's up axis
  bool triangulate = true;              // split polygons into triangles (else polygons are an error)
  bool join_identical_vertices = true;  // merge vertices equal in position, colour and uv
  std::string category_file;            // JSON name → category; "" = <file>.categories.json if present
  double timeout_s = 0.0;               // the parser (a child process) is stopped after this long,
                                        // seconds; 0 = from the file size (parserTimeout)
  int max_memory_mb = 4096;             // memory the parser may add to what it inherits, MiB
  double semantic_max_distance_m = 0.1; // HM3D: render triangles farther than this from the semantic
                                        // mesh get the 'unknown' instance
  void validate(const ConfigKey& key = {}) const;  // throws tango::Error naming the bad field
  // Seconds the parser may run on a file of `file_bytes`: timeout_s, or when it is 0,
  // 5 s + 1 s per MiB (a few seconds for a small file, minutes for a 100 MB scene).
  double parserTimeout(std::uintmax_t file_bytes) const;
  template <class V>
  void visit(V&& v) {
    v("unit_scale", unit_scale, "metres per file unit");
    v("up_axis", up_axis, "up axis of the file (z-up files are rotated to y-up)");
    v("triangulate", triangulate, "split polygons into triangles");
    v("join_identical_vertices", join_identical_vertices, "merge identical vertices");
    v("category_file", category_file, "JSON side file name -> category; empty = <file>.categories.json if present");
    v("timeout_s", timeout_s, "seconds before the mesh parser is stopped (corrupt files can make it loop); 0 = 5 s + 1 s per MiB");
    v("max_memory_mb", max_memory_mb, "memory the mesh parser may use, MiB (corrupt files can make it grow)");
    v("semantic_max_distance_m", semantic_max_distance_m,
      "HM3D: largest distance from a render triangle to the semantic mesh that takes its instance, metres");
  }
};

// File extensions importMesh accepts (lowercase, with the dot).
const std::vector<std::string>& supportedMeshExtensions();

Scene importMesh(const std::filesystem::path& file, const MeshImportOptions& options = {});

// Category of a node name: lowercased, numeric suffixes stripped ("chair_3",
// "Chair.001", "chair 2" → "chair"), '_' and '-' read as spaces ("Floor_Mat" → "floor
// mat"), then common synonyms mapped to the vocabulary of scene.hpp ("tv",
// "television", "monitor" → "tv_monitor"; "couch" → "sofa"; "potted plant" → "plant").
// "unknown" if nothing is left.
std::string categoryFromName(const std::string& name);

}  // namespace tango::sim
