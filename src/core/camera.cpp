#include "core/camera.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace tango {

void CameraConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(hfov_deg) && hfov_deg > 1.0 && hfov_deg < 179.0, "{} = {}: expected in (1, 179)",
          key("hfov_deg"), hfov_deg);
  require(width >= 8 && width <= 8192, "{} = {}: expected in [8, 8192]", key("width"), width);
  require(height >= 8 && height <= 8192, "{} = {}: expected in [8, 8192]", key("height"), height);
  require(std::isfinite(height_m) && height_m > 0.0 && height_m < 10.0, "{} = {}: expected in (0, 10)", key("height_m"),
          height_m);
  require(std::isfinite(max_depth_m) && max_depth_m > 0.0 && max_depth_m <= 1000.0, "{} = {}: expected in (0, 1000]",
          key("max_depth_m"), max_depth_m);
}

Intrinsics Intrinsics::fromConfig(const CameraConfig& config) {
  config.validate(ConfigKey("camera"));  // the argument's name: "camera.width = 2: ..."
  Intrinsics k;
  k.width = config.width;
  k.height = config.height;
  const double t = std::tan(config.hfov_deg * std::numbers::pi / 360.0);
  k.fx = (config.width / 2.0) / t;
  if (config.reference_intrinsics) {
    k.fy = (config.height / 2.0) / t;
    k.cx = config.width / 2.0;
    k.cy = config.height / 2.0;
  } else {
    k.fy = k.fx;
    k.cx = (config.width - 1) / 2.0;
    k.cy = (config.height - 1) / 2.0;
  }
  return k;
}

}  // namespace tango
