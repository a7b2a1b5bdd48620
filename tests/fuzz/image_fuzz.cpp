// PNG, TIFF and JPEG inputs (core/image_io.cpp: header checks, then OpenCV's decoders),
// as control inputs, teach images and textures reach them.
#include "control/control_io.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    tango::decodeImage(bytes, "fuzz input");
  } catch (const tango::Error&) {
    return 0;
  }
  // Decodable: also through the control-input conversions, by extension.
  const auto path = tango::fuzz::scratchDir() / (bytes[0] == '\x89' ? "input.png" : "input.tif");
  tango::fuzz::writeFile(path, bytes);
  for (auto kind : {tango::control::ArrayKind::kDepth, tango::control::ArrayKind::kTraversable,
                    tango::control::ArrayKind::kGoalMask, tango::control::ArrayKind::kInstances}) {
    try {
      tango::control::loadControlArray(path, kind);
    } catch (const tango::Error&) {
    }
  }
  return 0;
}
