#pragma once
// Writers of small mesh files (OBJ, PLY, Collada, glTF, GLB) of axis-aligned boxes with
// known names, bounds and colours, for the import tests. Written by hand so the tests
// exercise the importer on files no tango code produced.
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace tango::test {

struct Box {
  std::string name;
  std::array<float, 3> min;
  std::array<float, 3> max;
  std::array<std::uint8_t, 3> color;  // RGB: vertex colour (PLY, glTF) or material colour
};

// Corners of a box in the order the faces below use.
inline std::vector<std::array<float, 3>> boxCorners(const std::array<float, 3>& lo, const std::array<float, 3>& hi) {
  std::vector<std::array<float, 3>> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  return v;
}

// 12 outward triangles over boxCorners indices.
inline const std::vector<std::array<int, 3>>& boxTriangles() {
  static const std::vector<std::array<int, 3>> k{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return k;
}

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// One `o` object per box, each with its own material (Kd = colour) in <path>.mtl.
inline void writeObj(const std::filesystem::path& path, const std::vector<Box>& boxes) {
  std::string obj = fmt::format("mtllib {}.mtl\n", path.stem().string());
  std::string mtl;
  int base = 1;
  for (const auto& b : boxes) {
    mtl += fmt::format("newmtl mat_{}\nKd {} {} {}\n", b.name, b.color[0] / 255.0, b.color[1] / 255.0,
                       b.color[2] / 255.0);
    obj += fmt::format("o {}\nusemtl mat_{}\n", b.name, b.name);
    for (const auto& c : boxCorners(b.min, b.max)) obj += fmt::format("v {} {} {}\n", c[0], c[1], c[2]);
    for (const auto& t : boxTriangles()) obj += fmt::format("f {} {} {}\n", t[0] + base, t[1] + base, t[2] + base);
    base += 8;
  }
  writeText(path, obj);
  writeText(path.parent_path() / (path.stem().string() + ".mtl"), mtl);
}

// ASCII PLY of all boxes with per-vertex colours (PLY has no object names).
inline void writePly(const std::filesystem::path& path, const std::vector<Box>& boxes,
                     const std::vector<std::array<int, 3>>& extra_faces = {}) {
  std::string verts, faces;
  int base = 0;
  for (const auto& b : boxes) {
    for (const auto& c : boxCorners(b.min, b.max))
      verts += fmt::format("{} {} {} {} {} {}\n", c[0], c[1], c[2], b.color[0], b.color[1], b.color[2]);
    for (const auto& t : boxTriangles()) faces += fmt::format("3 {} {} {}\n", t[0] + base, t[1] + base, t[2] + base);
    base += 8;
  }
  for (const auto& t : extra_faces) faces += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  const std::string header = fmt::format(
      "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face {}\n"
      "property list uchar int vertex_indices\nend_header\n",
      base, boxTriangles().size() * boxes.size() + extra_faces.size());
  writeText(path, header + verts + faces);
}

// Collada 1.4.1: one node per box, the geometry a box at the origin of size (max - min)
// placed by a <translate> of min, so node transforms are exercised.
inline void writeDae(const std::filesystem::path& path, const std::vector<Box>& boxes, const char* up_axis = "Y_UP") {
  std::string geometries, nodes;
  for (const auto& b : boxes) {
    std::string pos, idx;
    for (const auto& c : boxCorners({0, 0, 0}, {b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]}))
      pos += fmt::format("{} {} {} ", c[0], c[1], c[2]);
    for (const auto& t : boxTriangles()) idx += fmt::format("{} {} {} ", t[0], t[1], t[2]);
    geometries += fmt::format(
        R"(<geometry id="g_{0}" name="g_{0}"><mesh>
<source id="g_{0}_pos"><float_array id="g_{0}_pos_arr" count="24">{1}</float_array>
<technique_common><accessor source="#g_{0}_pos_arr" count="8" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="g_{0}_vtx"><input semantic="POSITION" source="#g_{0}_pos"/></vertices>
<triangles count="12"><input semantic="VERTEX" source="#g_{0}_vtx" offset="0"/><p>{2}</p></triangles>
</mesh></geometry>
)",
        b.name, pos, idx);
    nodes += fmt::format(R"(<node id="{0}" name="{0}" type="NODE"><translate>{1} {2} {3}</translate>
<instance_geometry url="#g_{0}"/></node>
)",
                         b.name, b.min[0], b.min[1], b.min[2]);
  }
  writeText(path, fmt::format(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>{}</up_axis></asset>
<library_geometries>
{}</library_geometries>
<library_visual_scenes><visual_scene id="scene" name="scene">
{}</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)",
                              up_axis, geometries, nodes));
}

inline std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 2]);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

template <class T>
void appendRaw(std::string& buf, const T& value) {
  buf.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Binary glTF: 12-byte header, a JSON chunk and a BIN chunk, each padded to 4 bytes.
inline void writeGlbContainer(const std::filesystem::path& path, std::string json, std::string bin) {
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  std::string glb = "glTF";
  appendRaw(glb, std::uint32_t{2});
  appendRaw(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  appendRaw(glb, static_cast<std::uint32_t>(json.size()));
  glb += "JSON";
  glb += json;
  appendRaw(glb, static_cast<std::uint32_t>(bin.size()));
  glb.append("BIN\0", 4);
  glb += bin;
  writeText(path, glb);
}

// glTF 2.0 (text with a base64 buffer, or binary GLB): one node per box with a
// translation of min, its mesh a box at the origin with COLOR_0 = the box colour and
// a white material (so the colours can only come from COLOR_0).
inline void writeGltf(const std::filesystem::path& path, const std::vector<Box>& boxes, bool binary) {
  std::string bin, views, accessors, meshes, nodes, materials, scene_nodes;
  int view = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    const std::array<float, 3> size{b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]};
    const std::size_t pos_off = bin.size();
    for (const auto& c : boxCorners({0, 0, 0}, size))
      for (float x : c) appendRaw(bin, x);
    const std::size_t col_off = bin.size();
    for (int v = 0; v < 8; ++v)
      for (int k = 0; k < 3; ++k) appendRaw(bin, b.color[k] / 255.0f);
    const std::size_t idx_off = bin.size();
    for (const auto& t : boxTriangles())
      for (int x : t) appendRaw(bin, static_cast<std::uint32_t>(x));
    const std::string sep = i == 0 ? "" : ",";
    views += fmt::format(
        R"({0}{{"buffer":0,"byteOffset":{1},"byteLength":96}},{{"buffer":0,"byteOffset":{2},"byteLength":96}},{{"buffer":0,"byteOffset":{3},"byteLength":144}})",
        sep, pos_off, col_off, idx_off);
    accessors += fmt::format(
        R"({0}{{"bufferView":{1},"componentType":5126,"count":8,"type":"VEC3","min":[0,0,0],"max":[{4},{5},{6}]}},)"
        R"({{"bufferView":{2},"componentType":5126,"count":8,"type":"VEC3"}},)"
        R"({{"bufferView":{3},"componentType":5125,"count":36,"type":"SCALAR"}})",
        sep, view, view + 1, view + 2, size[0], size[1], size[2]);
    meshes += fmt::format(
        R"({0}{{"name":"mesh_{1}","primitives":[{{"attributes":{{"POSITION":{2},"COLOR_0":{3}}},"indices":{4},"material":{5}}}]}})",
        sep, b.name, view, view + 1, view + 2, i);
    materials += fmt::format(R"({}{{"pbrMetallicRoughness":{{"baseColorFactor":[1,1,1,1]}}}})", sep);
    nodes += fmt::format(R"({}{{"name":"{}","mesh":{},"translation":[{},{},{}]}})", sep, b.name, i, b.min[0],
                         b.min[1], b.min[2]);
    scene_nodes += fmt::format("{}{}", sep, i);
    view += 3;
  }
  const std::string buffer =
      binary ? fmt::format(R"({{"byteLength":{}}})", bin.size())
             : fmt::format(R"({{"byteLength":{},"uri":"data:application/octet-stream;base64,{}"}})", bin.size(),
                           base64(bin));
  std::string json = fmt::format(
      R"({{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[{}]}}],"nodes":[{}],"meshes":[{}],"materials":[{}],"accessors":[{}],"bufferViews":[{}],"buffers":[{}]}})",
      scene_nodes, nodes, meshes, materials, accessors, views, buffer);
  if (!binary) {
    writeText(path, json);
    return;
  }
  writeGlbContainer(path, std::move(json), std::move(bin));
}

// GLB node "Painting_1": a unit quad in the xy plane with uvs (0,0) at (0,0) and (1,1)
// at (1,1) (glTF uv: (0, 0) = top-left), textured by the embedded image `png`.
inline void writeTexturedGlb(const std::filesystem::path& path, const std::string& png) {
  std::string bin;
  const float pos[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& p : pos)
    for (float x : p) appendRaw(bin, x);
  for (const auto& t : uv)
    for (float x : t) appendRaw(bin, x);
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) appendRaw(bin, i);
  const std::size_t img_off = bin.size();  // 48 + 32 + 24 = 104, 4-aligned
  bin += png;
  std::string json = fmt::format(
      R"({{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],)"
      R"("nodes":[{{"name":"Painting_1","mesh":0}}],)"
      R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":1}},"indices":2,"material":0}}]}}],)"
      R"("materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}}],)"
      R"("textures":[{{"source":0}}],"images":[{{"bufferView":3,"mimeType":"image/png"}}],)"
      R"("accessors":[{{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},)"
      R"({{"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"}},)"
      R"({{"bufferView":2,"componentType":5125,"count":6,"type":"SCALAR"}}],)"
      R"("bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":48}},{{"buffer":0,"byteOffset":48,"byteLength":32}},)"
      R"({{"buffer":0,"byteOffset":80,"byteLength":24}},{{"buffer":0,"byteOffset":{},"byteLength":{}}}],)"
      R"("buffers":[{{"byteLength":{}}}]}})",
      img_off, png.size(), bin.size());
  writeGlbContainer(path, std::move(json), std::move(bin));
}

}  // namespace tango::test
