#include "sim/mesh_import.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/json_reader.hpp"
#include "sim/mesh_loader.hpp"

namespace tango::sim {
namespace fs = std::filesystem;
namespace {

using detail::lowercase;

// "chair_3.001" → "chair": repeatedly drops trailing digits and separators.
std::string stripNumericSuffix(std::string s) {
  auto is_sep = [](char c) { return c == '.' || c == '_' || c == '-' || c == ' ' || c == '#'; };
  while (!s.empty() && (std::isdigit(static_cast<unsigned char>(s.back())) || is_sep(s.back()))) s.pop_back();
  return s;
}

using CategoryMap = std::map<std::string, std::string>;

// The side file named in the options (must exist) or <file>.categories.json (if present).
std::optional<CategoryMap> readCategoryFile(const fs::path& mesh_file, const MeshImportOptions& options) {
  fs::path path = options.category_file;
  if (path.empty()) {
    path = mesh_file.string() + ".categories.json";
    if (!fs::exists(path)) return std::nullopt;
  }
  const nlohmann::json json = parseJsonText(readTextFile(path.string()), "category file '" + path.string() + "'");
  require(json.is_object(), "category file '{}': expected a JSON object {{\"<node name>\": \"<category>\"}}",
          path.string());
  CategoryMap map;
  for (const auto& [name, value] : json.items()) {
    require(value.is_string() && !value.get<std::string>().empty(),
            "category file '{}': value of '{}' is {}: expected a non-empty category string", path.string(), name,
            value.dump());
    map[name] = value.get<std::string>();
  }
  return map;
}

// assimp names nodes it makes up itself ("<PLY_Root>", the OBJ root after the file).
bool isGeneratedName(const std::string& name, const fs::path& file) {
  return name.empty() || name.front() == '<' || name == file.filename().string() || name == "RootNode";
}

}  // namespace

const EnumNames<UpAxis>& enumNames(UpAxis) {
  static const EnumNames<UpAxis> k("up axis", {{UpAxis::kY, "y"}, {UpAxis::kZ, "z"}});
  return k;
}

void MeshImportOptions::validate(const ConfigKey& key) const {
  require(std::isfinite(unit_scale) && unit_scale > 0.0, "{} = {}: expected > 0", key("unit_scale"), unit_scale);
  require(std::isfinite(timeout_s) && timeout_s >= 0.0, "{} = {}: expected >= 0 (0 = from the file size)",
          key("timeout_s"), timeout_s);
  require(max_memory_mb >= 64 && max_memory_mb <= (1 << 24), "{} = {}: expected 64..16777216", key("max_memory_mb"),
          max_memory_mb);
  require(std::isfinite(semantic_max_distance_m) && semantic_max_distance_m > 0.0, "{} = {}: expected > 0",
          key("semantic_max_distance_m"), semantic_max_distance_m);
}

double MeshImportOptions::parserTimeout(std::uintmax_t file_bytes) const {
  return timeout_s > 0 ? timeout_s : 5.0 + static_cast<double>(file_bytes) / (1 << 20);
}

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> k{".glb", ".gltf", ".obj", ".ply", ".dae"};
  return k;
}

std::string categoryFromName(const std::string& name) {
  std::string s = stripNumericSuffix(lowercase(name));
  std::string words;  // '_' and '-' as spaces, runs of spaces collapsed, trimmed
  for (char c : s) {
    if (c == '_' || c == '-' || c == ' ') {
      if (!words.empty() && words.back() != ' ') words.push_back(' ');
    } else {
      words.push_back(c);
    }
  }
  while (!words.empty() && words.back() == ' ') words.pop_back();
  if (words.empty()) return "unknown";
  static const std::map<std::string, std::string> kSynonyms{{"tv", "tv_monitor"},
                                                            {"tv monitor", "tv_monitor"},
                                                            {"television", "tv_monitor"},
                                                            {"monitor", "tv_monitor"},
                                                            {"tv screen", "tv_monitor"},
                                                            {"tvmonitor", "tv_monitor"},
                                                            {"couch", "sofa"},
                                                            {"settee", "sofa"},
                                                            {"potted plant", "plant"},
                                                            {"houseplant", "plant"},
                                                            {"house plant", "plant"},
                                                            {"plant pot", "plant"},
                                                            {"toilet bowl", "toilet"},
                                                            {"wc", "toilet"},
                                                            {"flooring", "floor"}};
  if (auto it = kSynonyms.find(words); it != kSynonyms.end()) return it->second;
  return words;
}

namespace detail {

std::vector<std::uint32_t> appendMeshGeometry(Scene& scene, const LoadedMesh& mesh) {
  const bool any_textured = std::any_of(mesh.parts.begin(), mesh.parts.end(), [](auto& p) { return p.texture >= 0; });
  const bool any_plain = std::any_of(mesh.parts.begin(), mesh.parts.end(), [](auto& p) { return p.texture < 0; });
  std::vector<std::uint32_t> part_of_triangle;
  for (std::size_t k = 0; k < mesh.parts.size(); ++k) {
    const MeshPart& part = mesh.parts[k];
    if (part.triangles.empty()) continue;
    const auto offset = static_cast<std::uint32_t>(scene.vertices.size());
    scene.vertices.insert(scene.vertices.end(), part.positions.begin(), part.positions.end());
    for (const auto& t : part.triangles) scene.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    part_of_triangle.insert(part_of_triangle.end(), part.triangles.size(), static_cast<std::uint32_t>(k));
    if (any_plain) {
      if (!part.colors.empty())
        scene.vertex_colors.insert(scene.vertex_colors.end(), part.colors.begin(), part.colors.end());
      else
        scene.vertex_colors.insert(scene.vertex_colors.end(), part.positions.size(), part.diffuse);
    }
    if (any_textured) {
      if (!part.uvs.empty())
        scene.vertex_uvs.insert(scene.vertex_uvs.end(), part.uvs.begin(), part.uvs.end());
      else
        scene.vertex_uvs.insert(scene.vertex_uvs.end(), part.positions.size(), Vec2f::Zero());
    }
  }
  return part_of_triangle;
}

}  // namespace detail

Scene importMesh(const fs::path& file, const MeshImportOptions& options) {
  detail::LoadedMesh mesh = detail::loadMeshFile(file, options);
  const std::optional<CategoryMap> side = readCategoryFile(file, options);

  Scene scene;
  scene.source = file.string();
  const std::vector<std::uint32_t> part_of_triangle = detail::appendMeshGeometry(scene, mesh);
  scene.texture_images = std::move(mesh.textures);

  std::map<std::string, std::uint32_t> id_of_name;
  std::vector<std::uint32_t> id_of_part(mesh.parts.size(), 0);
  std::vector<std::string> used_side_keys;
  for (std::size_t k = 0; k < mesh.parts.size(); ++k) {
    const detail::MeshPart& part = mesh.parts[k];
    if (part.triangles.empty()) continue;
    std::string name = !isGeneratedName(part.node_name, file) ? part.node_name : part.mesh_name;
    const bool generated = isGeneratedName(name, file);
    if (generated) name = fmt::format("object_{}", scene.instances.size() + 1);
    auto [it, inserted] = id_of_name.emplace(name, static_cast<std::uint32_t>(scene.instances.size() + 1));
    if (inserted) {
      Instance inst;
      inst.id = it->second;
      inst.name = name;
      inst.category = generated ? "unknown" : categoryFromName(name);
      if (side) {
        for (const std::string& key : {name, stripNumericSuffix(lowercase(name))}) {
          if (auto s = side->find(key); s != side->end()) {
            inst.category = s->second;
            used_side_keys.push_back(key);
            break;
          }
        }
      }
      inst.texture.kind = SurfaceTexture::Kind::kVertexColor;
      inst.texture.base = part.diffuse;
      scene.instances.push_back(std::move(inst));
    }
    Instance& inst = scene.instances[it->second - 1];
    if (part.texture >= 0 && inst.texture.kind != SurfaceTexture::Kind::kImage) {
      inst.texture.kind = SurfaceTexture::Kind::kImage;
      inst.texture.image = part.texture;
    }
    id_of_part[k] = inst.id;
  }
  require(!scene.triangles.empty(), "mesh file '{}' contains no triangles", file.string());
  scene.triangle_instance.reserve(part_of_triangle.size());
  for (std::uint32_t k : part_of_triangle) scene.triangle_instance.push_back(id_of_part[k]);
  // An instance whose parts sample different images (or none) needs a texture per triangle.
  bool mixed = false;
  for (std::size_t k = 0; k < mesh.parts.size() && !mixed; ++k) {
    const Instance* inst = id_of_part[k] != 0 ? scene.instance(id_of_part[k]) : nullptr;
    mixed = inst && inst->texture.kind == SurfaceTexture::Kind::kImage && mesh.parts[k].texture != inst->texture.image;
  }
  if (mixed)
    for (std::uint32_t k : part_of_triangle) scene.triangle_texture.push_back(mesh.parts[k].texture);
  if (side)
    for (const auto& [key, category] : *side)
      if (std::find(used_side_keys.begin(), used_side_keys.end(), key) == used_side_keys.end())
        spdlog::warn("mesh file '{}': category file entry '{}' matches no node", file.string(), key);
  scene.updateBounds();
  scene.validate();
  return scene;
}

}  // namespace tango::sim
