// HM3D semantic tables, <scene>.semantic.txt (sim/hm3d_semantic.cpp).
#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "sim/hm3d_semantic.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tango::fuzz::scratchDir() / "scene.semantic.txt";
  tango::fuzz::writeFile(path, {reinterpret_cast<const char*>(data), size});
  try {
    tango::sim::readHm3dSemanticTable(path);
  } catch (const tango::Error&) {
  }
  return 0;
}
