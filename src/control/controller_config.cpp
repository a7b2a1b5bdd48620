#include "control/controller_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::control {

void RoboHopConfig::validate() const {
  require(std::isfinite(gain), "robohop.gain = {}: expected finite", gain);
  require(std::isfinite(tau) && tau >= 0.0 && tau <= 100.0, "robohop.tau = {}: expected in [0, 100]", tau);
  require(std::isfinite(v_m) && v_m >= 0.0 && v_m <= 5.0, "robohop.v_m = {}: expected in [0, 5]", v_m);
  require(std::isfinite(outlier_cost), "robohop.outlier_cost = {}: expected finite", outlier_cost);
  require(std::isfinite(degenerate_yaw_rad) && std::abs(degenerate_yaw_rad) <= 3.15,
          "robohop.degenerate_yaw_rad = {}: expected in [-pi, pi]", degenerate_yaw_rad);
  require(std::isfinite(degenerate_v_m) && degenerate_v_m >= 0.0 && degenerate_v_m <= 5.0,
          "robohop.degenerate_v_m = {}: expected in [0, 5]", degenerate_v_m);
}

RoboHopConfig tangoFallbackPreset() {
  RoboHopConfig c;
  c.gain = 1.0;
  c.tau = 10.0;
  c.v_m = 0.01;
  c.degenerate_v_m = 0.01;
  return c;
}

void TangoControllerConfig::validate() const {
  bev.validate();
  require(std::isfinite(v_m) && v_m >= 0.0 && v_m <= 5.0, "controller.v_m = {}: expected in [0, 5]", v_m);
  require(std::isfinite(kp) && std::isfinite(ki) && std::isfinite(kd), "controller.kp/ki/kd = {}/{}/{}: expected finite",
          kp, ki, kd);
  require(std::isfinite(time_delta_s) && time_delta_s > 0.0, "controller.time_delta_s = {}: expected > 0", time_delta_s);
  require(path_stride >= 1 && path_stride <= 100, "controller.path_stride = {}: expected in [1, 100]", path_stride);
  require(spline_samples >= 2 && spline_samples <= 10000, "controller.spline_samples = {}: expected in [2, 10000]",
          spline_samples);
  require(min_free_cells >= 0, "controller.min_free_cells = {}: expected >= 0", min_free_cells);
  fallback.validate();
}

}  // namespace tango::control
