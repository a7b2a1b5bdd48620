#include "nav/nav_step_json.hpp"

#include <nlohmann/json.hpp>

namespace tango::nav {
namespace {
template <class T>
nlohmann::json orNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json navStepJson(const NavStep& s) {
  return {{"v_m", s.displacement.v_m},
          {"yaw_rad", s.displacement.yaw_rad},
          {"linear_m_s", s.velocity.linear_m_s},
          {"angular_rad_s", s.velocity.angular_rad_s},
          {"limited", s.velocity.limited},
          {"dt_s", s.dt_s},
          {"acting", control::toString(s.control.acting)},
          {"reason", control::toString(s.control.reason)},
          {"localization", enumName(s.localization)},
          {"image", orNull(s.image)},
          {"confidence", orNull(s.confidence)},
          {"path_length", orNull(s.path_length)},
          {"goal_distance_m", orNull(s.goal_distance_m)},
          {"arrived", s.arrived}};
}

}  // namespace tango::nav
