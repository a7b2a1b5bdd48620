// .npy files as `tango control step --depth/--traversable/--goal-mask` and
// tango.read_npy read them (core/npy.cpp), then the conversions control_io applies.
#include "control/control_io.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tango::fuzz::scratchDir() / "input.npy";
  tango::fuzz::writeFile(path, {reinterpret_cast<const char*>(data), size});
  try {
    tango::readNpy(path);
    for (auto kind : {tango::control::ArrayKind::kDepth, tango::control::ArrayKind::kTraversable,
                      tango::control::ArrayKind::kGoalMask, tango::control::ArrayKind::kInstances})
      tango::control::loadControlArray(path, kind);
  } catch (const tango::Error&) {
  }
  return 0;
}
