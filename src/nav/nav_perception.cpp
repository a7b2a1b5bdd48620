#include "nav/nav_perception.hpp"

#include <cmath>
#include <numbers>

namespace tango::nav {

NavPerception::NavPerception(const perception::PerceptionConfig& config, const perception::PerceptionContext& context)
    : context_(context),
      segmenter_(perception::makeSegmenter(config, context)),
      depth_(perception::makeDepthSource(config, context)),
      traversability_(perception::makeTraversability(config, context)) {}

CameraConfig cameraWithIntrinsics(const CameraConfig& base, const Intrinsics& k) {
  CameraConfig c = base;
  c.width = k.width;
  c.height = k.height;
  c.hfov_deg = 2.0 * std::atan(k.width / (2.0 * k.fx)) * 180.0 / std::numbers::pi;
  c.reference_intrinsics = false;
  return c;
}

}  // namespace tango::nav
