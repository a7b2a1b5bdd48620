#include "sim/gltf_probe.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "sim/mesh_loader.hpp"

namespace tango::sim::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxJsonBytes = std::size_t{256} << 20;  // larger JSON: leave it to assimp

// The JSON text of a .gltf file, or the JSON chunk of a .glb; "" if unreadable (assimp reports that).
std::string gltfJson(const fs::path& file, bool binary) {
  std::ifstream in(file, std::ios::binary);
  if (!binary) {
    if (fs::file_size(file) > kMaxJsonBytes) return {};
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  // GLB: "glTF", version, length, then chunk 0 = (length, "JSON", bytes).
  std::array<char, 20> head{};
  if (!in.read(head.data(), head.size()) || std::memcmp(head.data(), "glTF", 4) != 0 ||
      std::memcmp(head.data() + 16, "JSON", 4) != 0)
    return {};
  std::uint32_t length = 0;
  std::memcpy(&length, head.data() + 12, 4);
  if (length > kMaxJsonBytes) return {};
  std::string json(length, '\0');
  if (!in.read(json.data(), length)) return {};
  return json;
}

}  // namespace

void checkGltfTextures(const fs::path& file) {
  const std::string ext = lowercaseExtension(file);
  if (ext != ".glb" && ext != ".gltf") return;
  const std::string json = gltfJson(file, ext == ".glb");
  for (const char* marker : {"KHR_texture_basisu", "GOOGLE_texture_basis", "image/ktx2", "image/basis"})
    require(json.find(marker) == std::string::npos,
            "mesh file '{}' has Basis Universal compressed textures ({}), which tango cannot decode: use the plain "
            "glb of the scene instead (for HM3D, the hm3d-<split>-glb-v0.2 release: <id>.glb, not <id>.basis.glb)",
            file.string(), marker);
}

}  // namespace tango::sim::detail
