// episode.json and dataset.json (sim/dataset.cpp): the first byte picks which.
#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "fuzz_util.hpp"
#include "sim/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool dataset = data[0] & 1;
  const auto dir = tango::fuzz::scratchDir() / "episode";
  tango::fuzz::writeFile(dir / (dataset ? "dataset.json" : "episode.json"),
                         {reinterpret_cast<const char*>(data) + 1, size - 1});
  try {
    if (dataset)
      tango::sim::loadDatasetIndex(dir);
    else
      tango::sim::loadEpisode(dir);
  } catch (const tango::Error&) {
  }
  return 0;
}
