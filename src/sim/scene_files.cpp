#include "sim/scene_files.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "sim/mesh_import.hpp"
#include "sim/mesh_loader.hpp"

namespace tango::sim {
namespace fs = std::filesystem;
namespace {

using detail::lowercase;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

fs::path normalAbsolute(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// Letters, digits, '.', '-', '_' (names become episode folder names); anything else is '_'.
std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return s;
}

struct Found {
  std::vector<fs::path> meshes, basis, semantic_meshes, tables;
};

// Adds one file to its id's entry; false if it is not a scene file.
bool classify(const fs::path& file, std::map<std::string, Found>& by_id) {
  const std::string name = file.filename().string(), lower = lowercase(name);
  auto id = [&](std::size_t tail) { return name.substr(0, name.size() - tail); };
  if (endsWith(lower, ".semantic.glb")) {
    by_id[id(13)].semantic_meshes.push_back(file);
  } else if (endsWith(lower, ".semantic.txt")) {
    by_id[id(13)].tables.push_back(file);
  } else if (endsWith(lower, ".basis.glb")) {
    by_id[id(10)].basis.push_back(file);
  } else {
    const auto& exts = supportedMeshExtensions();
    const std::string ext = detail::lowercaseExtension(file);
    if (std::find(exts.begin(), exts.end(), ext) == exts.end()) return false;
    by_id[file.stem().string()].meshes.push_back(file);
  }
  return true;
}

}  // namespace

SceneRef SceneFiles::ref(const fs::path& root, const MeshImportOptions& import) const {
  auto relative = [&](const fs::path& p) {
    if (p.empty()) return std::string();
    const fs::path rel = normalAbsolute(p).lexically_relative(normalAbsolute(root));
    return rel.empty() ? normalAbsolute(p).string() : rel.string();
  };
  SceneRef r;
  r.kind = isHm3d() ? SceneRef::Kind::kHm3d : SceneRef::Kind::kMesh;
  r.mesh_path = relative(mesh);
  r.semantic_mesh_path = relative(semantic_mesh);
  r.semantic_table_path = relative(semantic_table);
  r.mesh_import = import;
  return r;
}

std::vector<SceneFiles> findScenes(const std::vector<fs::path>& paths) {
  require(!paths.empty(), "no scene paths given: expected mesh files or folders");
  std::map<std::string, Found> by_id;
  for (const fs::path& path : paths) {
    require(fs::exists(path), "scene path '{}' does not exist", path.string());
    if (fs::is_regular_file(path)) {
      require(classify(path, by_id), "scene file '{}' is not a mesh (expected one of .glb .gltf .obj .ply .dae)",
              path.string());
      continue;
    }
    require(fs::is_directory(path), "scene path '{}' is neither a file nor a folder", path.string());
    bool any = false;
    for (const auto& entry : fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied))
      if (entry.is_regular_file()) any = classify(entry.path(), by_id) || any;
    require(any, "scene folder '{}' holds no mesh file (.glb .gltf .obj .ply .dae)", path.string());
  }

  std::vector<SceneFiles> scenes;
  for (auto& [id, f] : by_id) {
    for (auto* list : {&f.meshes, &f.basis, &f.semantic_meshes, &f.tables}) {
      for (auto& p : *list) p = normalAbsolute(p);
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    const std::vector<fs::path>& render = !f.meshes.empty() ? f.meshes : f.basis;
    const bool semantic = !f.semantic_meshes.empty() || !f.tables.empty();
    if (render.empty()) {
      fail("HM3D semantic files of '{}' ({}) have no render mesh {}.glb: expected it under the scene paths", id,
           (!f.semantic_meshes.empty() ? f.semantic_meshes : f.tables).front().string(), id);
    }
    if (semantic) {
      require(f.semantic_meshes.size() == 1 && f.tables.size() == 1 && render.size() == 1,
              "HM3D scene '{}': found {} render meshes, {} {}.semantic.glb and {} {}.semantic.txt: expected one each",
              id, render.size(), f.semantic_meshes.size(), id, f.tables.size(), id);
      scenes.push_back({safeName(id), render[0], f.semantic_meshes[0], f.tables[0]});
      continue;
    }
    for (const fs::path& mesh : render) {
      const std::string name = render.size() == 1 ? id : mesh.parent_path().filename().string() + "_" + id;
      scenes.push_back({safeName(name), mesh, {}, {}});
    }
  }
  std::sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (std::size_t i = 1; i < scenes.size(); ++i)
    require(scenes[i].name != scenes[i - 1].name, "scenes '{}' and '{}' are both named '{}': rename one",
            scenes[i - 1].mesh.string(), scenes[i].mesh.string(), scenes[i].name);
  return scenes;
}

fs::path commonSceneRoot(const std::vector<SceneFiles>& scenes) {
  std::optional<fs::path> root;
  for (const SceneFiles& s : scenes)
    for (const fs::path& file : {s.mesh, s.semantic_mesh, s.semantic_table}) {
      if (file.empty()) continue;
      const fs::path dir = normalAbsolute(file).parent_path();
      if (!root) {
        root = dir;
        continue;
      }
      fs::path common;
      for (auto a = root->begin(), b = dir.begin(); a != root->end() && b != dir.end() && *a == *b; ++a, ++b)
        common /= *a;
      root = common;
    }
  return root.value_or(fs::path());
}

}  // namespace tango::sim
