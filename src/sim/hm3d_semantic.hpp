#pragma once
// HM3D semantic layouts: the semantic mesh (`<scene>.semantic.glb`, or a PLY) whose
// vertex colours or painted texture encode object instances, plus its
// `<scene>.semantic.txt` table.
//
// Table format (HM3D v0.2, as habitat-sim's SemanticScene::loadHM3DHouse reads it):
//   line 1:   HM3D Semantic Annotations
//   then one object per line:  <id>,<RRGGBB>,"<category name>",<region id>
//   e.g.      1,D5C4B6,"wall",0
// id: unique integer >= 1 (habitat's semantic sensor value); colour: 6 hex digits,
// unique per object (upper or lower case); category: double-quoted, may contain
// commas; region id: integer (room). Empty lines are skipped; a trailing '\r' is ignored.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/mesh_import.hpp"
#include "sim/scene.hpp"

namespace tango::sim {

struct Hm3dSemanticObject {
  std::uint32_t id = 0;                 // >= 1
  std::array<std::uint8_t, 3> color{};  // RGB as in the mesh's vertex colours
  std::string category;                 // as in the file, quotes removed
  int region_id = -1;                   // room
  int line = 0;                         // 1-based line in the table (for messages)
};

// tango::Error naming the file (and the line number) if the file is missing, the header
// line is not "HM3D Semantic Annotations", a line has not 4 fields, an id is not an
// integer >= 1 or repeats, a colour is not 6 hex digits or repeats.
std::vector<Hm3dSemanticObject> readHm3dSemanticTable(const std::filesystem::path& semantic_txt);

// Scene with one instance per table object that owns triangles (Instance::id = table
// id, category = categoryFromName(table category), name = table category, texture =
// kVertexColor with base = its colour). A triangle's colour samples are its 3 vertex
// colours or, for a mesh painted through a texture (the HM3D v0.2 semantic.glb files
// are), the texels at its uv centroid and at a point a quarter of the way from each
// corner to the centroid. It goes to the object most samples name, colours not in the
// table ignored (ties: the earlier sample); triangles with no known colour go to one
// catch-all instance of category "unknown" with id = largest table id + 1. A triangle
// that straddles two painted regions goes wholly to one of them.
// Scene::vertex_colors keeps the semantic colours (texels at the vertex uvs). Vertices are
// never merged (options.join_identical_vertices is ignored): assimp's merge would join
// vertices of different colours on object borders. tango::Error
// as importMesh and readHm3dSemanticTable, or if the mesh has neither vertex colours nor
// a colour texture.
Scene importHm3dSemantic(const std::filesystem::path& semantic_mesh, const std::filesystem::path& semantic_txt,
                         const MeshImportOptions& options = {});

}  // namespace tango::sim
