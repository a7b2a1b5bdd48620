// Mesh import through the isolated parser child (sim/mesh_import.cpp, mesh_loader.cpp,
// isolated_call.cpp): the first byte picks the extension. assimp runs in the child, so
// its own coverage is not seen; what is fuzzed is that every answer of the child (a
// result, an error, a crash, a hang, a memory blow-up) becomes a Scene or a tango::Error.
#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "sim/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".dae", ".gltf", ".glb"};
  const auto path = tango::fuzz::scratchDir() / (std::string("mesh") + kExtensions[data[0] % 5]);
  tango::fuzz::writeFile(path, {reinterpret_cast<const char*>(data) + 1, size - 1});
  tango::sim::MeshImportOptions options;
  options.timeout_s = 3.0;        // well under libFuzzer's -timeout
  options.max_memory_mb = 512;    // well under libFuzzer's -rss_limit_mb
  try {
    tango::sim::importMesh(path, options);
  } catch (const tango::Error&) {
  }
  return 0;
}
