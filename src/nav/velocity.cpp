#include "nav/velocity.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tango::nav {

VelocityCommand velocityCommand(const Command& displacement, double dt_s, const VelocityConfig& limits) {
  require(std::isfinite(dt_s) && dt_s > 0.0, "velocity: step time {} s: expected > 0", dt_s);
  require(std::isfinite(displacement.v_m) && std::isfinite(displacement.yaw_rad),
          "velocity: displacement v_m = {}, yaw_rad = {}: expected finite", displacement.v_m, displacement.yaw_rad);
  VelocityCommand out;
  out.linear_m_s = displacement.v_m / dt_s;
  out.angular_rad_s = -displacement.yaw_rad / dt_s;  // controller: > 0 right; REP 103: > 0 left
  double scale = 1.0;
  if (std::abs(out.linear_m_s) > limits.max_linear_m_s) scale = limits.max_linear_m_s / std::abs(out.linear_m_s);
  if (std::abs(out.angular_rad_s) * scale > limits.max_angular_rad_s)
    scale = limits.max_angular_rad_s / std::abs(out.angular_rad_s);
  if (scale < 1.0) {
    out.linear_m_s *= scale;
    out.angular_rad_s *= scale;
    out.limited = true;
  }
  return out;
}

}  // namespace tango::nav
