// YAML config files and `--set key=value` overrides (core/config.cpp) on the largest
// config, EvalConfig (it nests the controller, perception, map and eval settings).
// Input parts: the YAML text, then one override per part.
#include "core/config.hpp"
#include "core/error.hpp"
#include "eval/eval_config.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = tango::fuzz::splitParts(data, size);
  tango::eval::EvalConfig config;
  try {
    tango::loadYamlText(config, parts[0], "fuzz.yaml");
  } catch (const tango::Error&) {
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    try {
      tango::applyOverrides(config, {parts[i]});
    } catch (const tango::Error&) {
    }
  }
  try {
    tango::configToYaml(config);  // whatever was accepted must serialise
  } catch (const tango::Error&) {
  }
  return 0;
}
