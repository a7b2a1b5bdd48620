#pragma once
// A small binary glTF (GLB) writer for test and benchmark fixtures: named nodes, each one
// mesh of one triangle primitive with optional uvs, vertex colours and an embedded image
// texture (PNG/JPEG bytes). Written by hand so the importer reads files no tango code
// made for itself; large meshes (benchmarks) are fine.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/mesh_fixtures.hpp"  // appendRaw, writeGlbContainer

namespace tango::test {

struct GlbMesh {
  std::string name;                                // node name
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<float, 2>> uvs;           // empty: none (glTF uv (0, 0) = top-left)
  std::vector<std::array<float, 3>> colors;        // empty: none; COLOR_0 in [0, 1]
  std::vector<std::uint32_t> indices;              // triangles
  int image = -1;                                  // texture: index into the images, -1 none
};

struct GlbImage {
  std::string bytes;  // encoded PNG or JPEG
  std::string mime;   // "image/png", "image/jpeg" (or anything, for error tests)
};

// `extensions` go to extensionsUsed and extensionsRequired (e.g. "KHR_texture_basisu").
inline void writeGlb(const std::filesystem::path& path, const std::vector<GlbMesh>& meshes,
                     const std::vector<GlbImage>& images = {}, const std::vector<std::string>& extensions = {}) {
  std::string bin, views, accessors, mesh_json, nodes, materials, scene_nodes, textures, image_json;
  int view = 0, accessor = 0;
  auto addView = [&](const std::string& bytes) {
    while (bin.size() % 4) bin.push_back('\0');
    views += fmt::format(R"({}{{"buffer":0,"byteOffset":{},"byteLength":{}}})", view ? "," : "", bin.size(),
                         bytes.size());
    bin += bytes;
    return view++;
  };
  auto addAccessor = [&](int v, int component, std::size_t count, const char* type, const std::string& extra) {
    accessors += fmt::format(R"({}{{"bufferView":{},"componentType":{},"count":{},"type":"{}"{}}})",
                             accessor ? "," : "", v, component, count, type, extra);
    return accessor++;
  };
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const GlbMesh& mesh = meshes[m];
    std::string pos_bytes, uv_bytes, col_bytes, idx_bytes;
    std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const auto& p : mesh.positions)
      for (int k = 0; k < 3; ++k) {
        appendRaw(pos_bytes, p[k]);
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    for (const auto& t : mesh.uvs) appendRaw(uv_bytes, t);
    for (const auto& c : mesh.colors) appendRaw(col_bytes, c);
    for (std::uint32_t i : mesh.indices) appendRaw(idx_bytes, i);
    std::string attributes = fmt::format(
        R"("POSITION":{})", addAccessor(addView(pos_bytes), 5126, mesh.positions.size(), "VEC3",
                                        fmt::format(R"(,"min":[{},{},{}],"max":[{},{},{}])", lo[0], lo[1], lo[2],
                                                    hi[0], hi[1], hi[2])));
    if (!mesh.uvs.empty())
      attributes += fmt::format(R"(,"TEXCOORD_0":{})", addAccessor(addView(uv_bytes), 5126, mesh.uvs.size(), "VEC2", ""));
    if (!mesh.colors.empty())
      attributes +=
          fmt::format(R"(,"COLOR_0":{})", addAccessor(addView(col_bytes), 5126, mesh.colors.size(), "VEC3", ""));
    const int indices = addAccessor(addView(idx_bytes), 5125, mesh.indices.size(), "SCALAR", "");
    const std::string sep = m == 0 ? "" : ",";
    mesh_json += fmt::format(R"({}{{"name":"mesh_{}","primitives":[{{"attributes":{{{}}},"indices":{},"material":{}}}]}})",
                             sep, mesh.name, attributes, indices, m);
    materials += mesh.image >= 0
                     ? fmt::format(R"({}{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":{}}}}}}})", sep, mesh.image)
                     : fmt::format(R"({}{{"pbrMetallicRoughness":{{"baseColorFactor":[1,1,1,1]}}}})", sep);
    nodes += fmt::format(R"({}{{"name":"{}","mesh":{}}})", sep, mesh.name, m);
    scene_nodes += fmt::format("{}{}", sep, m);
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::string sep = i == 0 ? "" : ",";
    image_json += fmt::format(R"({}{{"bufferView":{},"mimeType":"{}"}})", sep, addView(images[i].bytes), images[i].mime);
    textures += fmt::format(R"({}{{"source":{}}})", sep, i);
  }
  std::string ext;
  if (!extensions.empty()) {
    std::string list;
    for (std::size_t i = 0; i < extensions.size(); ++i) list += fmt::format("{}\"{}\"", i ? "," : "", extensions[i]);
    ext = fmt::format(R"(,"extensionsUsed":[{0}],"extensionsRequired":[{0}])", list);
  }
  std::string json = fmt::format(
      R"({{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[{}]}}],"nodes":[{}],"meshes":[{}],)"
      R"("materials":[{}],"accessors":[{}],"bufferViews":[{}],"buffers":[{{"byteLength":{}}}]{}{}{}}})",
      scene_nodes, nodes, mesh_json, materials, accessors, views, bin.size(),
      images.empty() ? "" : fmt::format(R"(,"images":[{}])", image_json),
      images.empty() ? "" : fmt::format(R"(,"textures":[{}])", textures), ext);
  writeGlbContainer(path, std::move(json), std::move(bin));
}

}  // namespace tango::test
