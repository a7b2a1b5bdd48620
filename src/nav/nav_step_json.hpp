#pragma once
// A NavStep as one JSON object (what `tango navigate` writes per frame and
// tango.NavStep.to_dict returns): the command, its step time, the acting controller and
// why, localisation, path length and arrival. Debug images are not included.
#include <nlohmann/json_fwd.hpp>

#include "nav/navigator.hpp"

namespace tango::nav {

// Keys: v_m, yaw_rad (displacement), linear_m_s, angular_rad_s, limited (velocity), dt_s,
// acting, reason, localization, image, path_length, goal_distance_m, arrived (null where
// unknown).
nlohmann::json navStepJson(const NavStep& step);

}  // namespace tango::nav
