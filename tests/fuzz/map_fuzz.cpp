// Map folders (topomap/map_io.cpp). Input parts: map.json, graph.json, then
// segments/00000.json, 00001.json, ... The harness rewrites map.json's "files" sizes and
// checksums to match the parts (when map.json is an object), so mutations reach the
// field checks behind the checksum instead of stopping at it.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "fuzz_util.hpp"
#include "topomap/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const std::vector<std::string> parts = tango::fuzz::splitParts(data, size);
  const fs::path dir = tango::fuzz::scratchDir() / "map";
  fs::remove_all(dir);
  fs::create_directories(dir / "segments");
  nlohmann::json files = nlohmann::json::object();
  for (std::size_t i = 1; i < parts.size() && i < 64; ++i) {
    const std::string rel = i == 1 ? "graph.json" : fmt::format("segments/{:05d}.json", i - 2);
    tango::fuzz::writeFile(dir / rel, parts[i]);
    files[rel] = {{"bytes", parts[i].size()}, {"fnv1a64", fmt::format("{:016x}", tango::fnv1a64(parts[i]))}};
  }
  std::string meta = parts[0];
  const nlohmann::json parsed = nlohmann::json::parse(meta, nullptr, false);
  if (parsed.is_object()) {
    nlohmann::json j = parsed;
    j["files"] = files;
    meta = j.dump();
  }
  tango::fuzz::writeFile(dir / "map.json", meta);
  try {
    tango::topomap::loadMap(dir);
  } catch (const tango::Error&) {
  }
  return 0;
}
