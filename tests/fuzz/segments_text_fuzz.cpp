// RoboHop segment text files, 'cost x y' per line (`tango control step --segments`,
// control/control_io.cpp), and the steering command computed from what they accept.
#include <cmath>

#include "control/control_io.hpp"
#include "control/robohop_controller.hpp"
#include "core/error.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tango::fuzz::scratchDir() / "segments.txt";
  tango::fuzz::writeFile(path, {reinterpret_cast<const char*>(data), size});
  try {
    tango::control::ControlInput input;
    tango::control::loadSegmentsInput(path, input);
    tango::control::RoboHopDebug debug;
    const auto command = tango::control::roboHopCommand(*input.segments, 320, {}, false, debug);
    if (!std::isfinite(command.yaw_rad) || std::abs(command.yaw_rad) > 100) __builtin_trap();  // unbounded steering
  } catch (const tango::Error&) {
  }
  return 0;
}
