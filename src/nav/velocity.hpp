#pragma once
// The velocity a robot base receives, from the controller's per-step displacement and the
// time the step covers. Base frame and sign as in ROS (REP 103): x forward, z up, so a
// positive angular velocity turns LEFT (counter-clockwise seen from above) — the
// opposite sign of the controller's yaw_rad, which is > 0 to the right.
#include "core/geometry.hpp"
#include "nav/nav_config.hpp"

namespace tango::nav {

struct VelocityCommand {
  double linear_m_s = 0.0;     // forward speed
  double angular_rad_s = 0.0;  // yaw rate, > 0 = turn left
  bool limited = false;        // scaled down to VelocityConfig's limits
};

// displacement / dt_s, scaled down by one factor for both components when either
// exceeds its limit, so the arc (the turning radius) the controller asked for is kept.
// tango::Error on a non-finite displacement or dt_s <= 0.
VelocityCommand velocityCommand(const Command& displacement, double dt_s, const VelocityConfig& limits);

}  // namespace tango::nav
