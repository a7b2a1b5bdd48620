#include "nav/nav_config.hpp"

#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"

namespace tango::nav {

void VelocityConfig::validate(const ConfigKey& key) const {
  require(std::isfinite(max_linear_m_s) && max_linear_m_s > 0.0 && max_linear_m_s <= 10.0,
          "{} = {}: expected in (0, 10]", key("max_linear_m_s"), max_linear_m_s);
  require(std::isfinite(max_angular_rad_s) && max_angular_rad_s > 0.0 && max_angular_rad_s <= 20.0,
          "{} = {}: expected in (0, 20]", key("max_angular_rad_s"), max_angular_rad_s);
}

void NavigatorConfig::validate(const ConfigKey& key) const {
  camera.validate(key / "camera");
  perception.validate(key / "perception");
  topological.validate(key / "topological");
  gt_metric.validate(key / "gt_metric");
  tango.validate(key / "tango");
  robohop.validate(key / "robohop");
  velocity.validate(key / "velocity");
  lost_recovery.validate(key / "lost_recovery");
  require(std::isfinite(arrive_distance_m) && arrive_distance_m > 0.0 && arrive_distance_m < 100.0,
          "{} = {}: expected in (0, 100)", key("arrive_distance_m"), arrive_distance_m);
}

NavigatorConfig loadNavigatorConfig(NavigatorConfig base, const std::string& path,
                                    const std::vector<std::string>& overrides) {
  applyFileAndOverrides(base, path, overrides);
  return base;
}

}  // namespace tango::nav
