#include "control/controller_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::control {

void RoboHopConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(gain), "{} = {}: expected finite", key("gain"), gain);
  require(std::isfinite(tau) && tau >= 0.0 && tau <= 100.0, "{} = {}: expected in [0, 100]", key("tau"), tau);
  require(std::isfinite(v_m) && v_m >= 0.0 && v_m <= 5.0, "{} = {}: expected in [0, 5]", key("v_m"), v_m);
  require(std::isfinite(outlier_cost), "{} = {}: expected finite", key("outlier_cost"), outlier_cost);
  require(std::isfinite(degenerate_yaw_rad) && std::abs(degenerate_yaw_rad) <= 3.15, "{} = {}: expected in [-pi, pi]",
          key("degenerate_yaw_rad"), degenerate_yaw_rad);
  require(std::isfinite(degenerate_v_m) && degenerate_v_m >= 0.0 && degenerate_v_m <= 5.0,
          "{} = {}: expected in [0, 5]", key("degenerate_v_m"), degenerate_v_m);
}

RoboHopConfig tangoFallbackPreset() {
  RoboHopConfig c;
  c.gain = 1.0;
  c.tau = 10.0;
  c.v_m = 0.01;
  c.degenerate_v_m = 0.01;
  return c;
}

void TangoControllerConfig::validate(const ConfigKey& key) const {
  bev.validate(key / "bev");
  require(std::isfinite(v_m) && v_m >= 0.0 && v_m <= 5.0, "{} = {}: expected in [0, 5]", key("v_m"), v_m);
  for (const auto& [name, gain] : {std::pair{"kp", kp}, {"ki", ki}, {"kd", kd}})
    require(std::isfinite(gain), "{} = {}: expected finite", key(name), gain);
  require(std::isfinite(time_delta_s) && time_delta_s > 0.0, "{} = {}: expected > 0", key("time_delta_s"),
          time_delta_s);
  require(path_stride >= 1 && path_stride <= 100, "{} = {}: expected in [1, 100]", key("path_stride"), path_stride);
  require(spline_samples >= 2 && spline_samples <= 10000, "{} = {}: expected in [2, 10000]", key("spline_samples"),
          spline_samples);
  require(min_free_cells >= 0, "{} = {}: expected >= 0", key("min_free_cells"), min_free_cells);
  fallback.validate(key / "fallback");
}

}  // namespace tango::control
