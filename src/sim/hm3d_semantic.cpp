#include "sim/hm3d_semantic.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <unordered_map>

#include "core/error.hpp"
#include "sim/mesh_loader.hpp"

namespace tango::sim {
namespace fs = std::filesystem;
namespace {

constexpr const char* kHeader = "HM3D Semantic Annotations";

std::uint32_t packColor(const std::array<std::uint8_t, 3>& c) {
  return (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | std::uint32_t{c[2]};
}

// Splits on commas outside double quotes; quotes are removed.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back().push_back(c);
  }
  return fields;
}

bool parseInt(const std::string& s, long long& out) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stoll(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

// Nearest texel of an RGB image at uv ((0, 0) = top-left; uv outside [0, 1) repeats).
std::array<std::uint8_t, 3> texel(const cv::Mat& rgb, const Vec2f& uv) {
  auto wrap = [](float x, int n) {
    const int i = static_cast<int>(std::floor((x - std::floor(x)) * static_cast<float>(n)));
    return std::clamp(i, 0, n - 1);
  };
  const auto& p = rgb.at<cv::Vec3b>(wrap(uv.y(), rgb.rows), wrap(uv.x(), rgb.cols));
  return {p[0], p[1], p[2]};
}

}  // namespace

std::vector<Hm3dSemanticObject> readHm3dSemanticTable(const fs::path& semantic_txt) {
  const std::string file = semantic_txt.string();
  std::ifstream in(semantic_txt, std::ios::binary);
  require(fs::is_regular_file(semantic_txt) && in.good(), "HM3D semantic table '{}' does not exist or is unreadable",
          file);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  require(line == kHeader, "HM3D semantic table '{}' line 1 is '{}': expected '{}'", file, line.substr(0, 80), kHeader);

  std::vector<Hm3dSemanticObject> objects;
  std::map<std::uint32_t, int> line_of_id, line_of_color;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fields = splitFields(line);
    require(fields.size() == 4,
            "HM3D semantic table '{}' line {} has {} fields: expected id,RRGGBB,\"category\",region", file, number,
            fields.size());
    Hm3dSemanticObject obj;
    obj.line = number;
    long long id = 0, region = 0;
    require(parseInt(fields[0], id) && id >= 1 && id <= 0xFFFFFFFEll,
            "HM3D semantic table '{}' line {}: id '{}': expected an integer >= 1", file, number, fields[0]);
    obj.id = static_cast<std::uint32_t>(id);
    const std::string& hex = fields[1];
    require(hex.size() == 6 && std::all_of(hex.begin(), hex.end(), [](unsigned char c) { return std::isxdigit(c); }),
            "HM3D semantic table '{}' line {}: colour '{}': expected 6 hex digits RRGGBB", file, number, hex);
    const auto rgb = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
    obj.color = {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
                 static_cast<std::uint8_t>(rgb)};
    obj.category = fields[2];
    require(parseInt(fields[3], region) && region >= -1 && region <= 1000000,
            "HM3D semantic table '{}' line {}: region '{}': expected an integer >= -1", file, number, fields[3]);
    obj.region_id = static_cast<int>(region);
    if (auto [it, ok] = line_of_id.emplace(obj.id, number); !ok)
      fail("HM3D semantic table '{}' line {}: id {} already used on line {}", file, number, obj.id, it->second);
    if (auto [it, ok] = line_of_color.emplace(rgb, number); !ok)
      fail("HM3D semantic table '{}' line {}: colour {} already used on line {}", file, number, hex, it->second);
    objects.push_back(std::move(obj));
  }
  require(!objects.empty(), "HM3D semantic table '{}' lists no objects", file);
  return objects;
}

Scene importHm3dSemantic(const fs::path& semantic_mesh, const fs::path& semantic_txt,
                         const MeshImportOptions& options) {
  const std::vector<Hm3dSemanticObject> table = readHm3dSemanticTable(semantic_txt);
  // Never merge vertices here: Debian's assimp joins vertices of equal position even when
  // their colours differ, which moves object borders (measured: 131 of 2126 triangles of
  // a house's semantic mesh took a neighbour's id).
  MeshImportOptions unmerged = options;
  unmerged.join_identical_vertices = false;
  detail::LoadedMesh mesh = detail::loadMeshFile(semantic_mesh, unmerged);
  require(std::any_of(mesh.parts.begin(), mesh.parts.end(),
                      [](auto& p) { return !p.colors.empty() || p.texture >= 0; }),
          "HM3D semantic mesh '{}' has no vertex colours and no colour texture: expected one colour per object",
          semantic_mesh.string());

  std::unordered_map<std::uint32_t, std::size_t> object_of_color;
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    object_of_color[packColor(table[i].color)] = i;
    max_id = std::max(max_id, table[i].id);
  }
  const std::uint32_t unknown_id = max_id + 1;
  // The object most samples name, unknown colours ignored, ties to the earlier sample.
  auto vote = [&](const std::vector<std::uint32_t>& samples) {
    std::uint32_t id = unknown_id;
    long best = 0;
    for (std::uint32_t color : samples) {
      auto it = object_of_color.find(color);
      if (it == object_of_color.end()) continue;
      const long votes = std::count(samples.begin(), samples.end(), color);
      if (votes > best) {
        best = votes;
        id = table[it->second].id;
      }
    }
    return id;
  };

  Scene scene;
  scene.source = semantic_mesh.string();
  std::vector<std::uint32_t> samples;
  for (const detail::MeshPart& part : mesh.parts) {
    const cv::Mat* texture = part.colors.empty() && part.texture >= 0 ? &mesh.textures[part.texture] : nullptr;
    const auto offset = static_cast<std::uint32_t>(scene.vertices.size());
    scene.vertices.insert(scene.vertices.end(), part.positions.begin(), part.positions.end());
    for (std::size_t v = 0; v < part.positions.size(); ++v)
      scene.vertex_colors.push_back(!part.colors.empty() ? part.colors[v]
                                    : texture          ? texel(*texture, part.uvs[v])
                                                       : std::array<std::uint8_t, 3>{0, 0, 0});
    for (const auto& t : part.triangles) {
      samples.clear();
      if (!part.colors.empty()) {
        for (auto v : t) samples.push_back(packColor(part.colors[v]));
      } else if (texture) {
        // Painted textures: sample the centroid and a point near each corner, inside the
        // triangle, so a corner on a region border does not decide alone.
        const Vec2f centroid = (part.uvs[t[0]] + part.uvs[t[1]] + part.uvs[t[2]]) / 3.0f;
        samples.push_back(packColor(texel(*texture, centroid)));
        for (auto v : t) samples.push_back(packColor(texel(*texture, 0.75f * part.uvs[v] + 0.25f * centroid)));
      }
      scene.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
      scene.triangle_instance.push_back(vote(samples));
    }
  }
  require(!scene.triangles.empty(), "HM3D semantic mesh '{}' contains no triangles", semantic_mesh.string());

  std::vector<bool> used(table.size(), false);
  bool any_unknown = false;
  std::unordered_map<std::uint32_t, std::size_t> object_of_id;
  for (std::size_t i = 0; i < table.size(); ++i) object_of_id[table[i].id] = i;
  for (std::uint32_t id : scene.triangle_instance) {
    if (id == unknown_id)
      any_unknown = true;
    else
      used[object_of_id.at(id)] = true;
  }
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!used[i]) continue;
    Instance inst;
    inst.id = table[i].id;
    inst.name = table[i].category;
    inst.category = categoryFromName(table[i].category);
    inst.texture.kind = SurfaceTexture::Kind::kVertexColor;
    inst.texture.base = table[i].color;
    scene.instances.push_back(std::move(inst));
  }
  if (any_unknown) {
    Instance inst;
    inst.id = unknown_id;
    inst.name = "unknown";
    inst.category = "unknown";
    inst.texture.kind = SurfaceTexture::Kind::kVertexColor;
    scene.instances.push_back(std::move(inst));
  }
  std::sort(scene.instances.begin(), scene.instances.end(), [](auto& a, auto& b) { return a.id < b.id; });
  scene.updateBounds();
  scene.validate();
  return scene;
}

}  // namespace tango::sim
