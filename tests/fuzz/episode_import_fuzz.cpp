// The reference implementation's episode files (dataset import-reference / import-habitat):
// the first byte picks agent_states.npy bytes (the npy header and the restricted pickle
// reader, sim/reference_episodes.cpp) or a habitat-lab episode file (plain or gzipped
// JSON, sim/habitat_episodes.cpp).
#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "sim/habitat_episodes.hpp"
#include "sim/reference_episodes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1) {
      const auto path = tango::fuzz::scratchDir() / "episodes.json.gz";
      tango::fuzz::writeFile(path, bytes);
      tango::sim::readHabitatEpisodes(path);
    } else {
      tango::sim::ReferenceEpisode episode;
      tango::sim::readAgentStates(bytes, "agent_states.npy", episode);
    }
  } catch (const tango::Error&) {
  }
  return 0;
}
