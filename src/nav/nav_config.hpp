#pragma once
// Everything a Navigator runs with (YAML / --set / Python through one field list,
// core/config.hpp). The live-frame perception back-ends come from `perception`; the
// matcher is always the map's (features must be comparable with the map's).
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "core/camera.hpp"
#include "core/config_key.hpp"
#include "nav/lost_recovery.hpp"
#include "nav/nav_modes.hpp"
#include "perception/perception_config.hpp"
#include "topomap/gt_metric.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::nav {

// Limits of the velocity command a robot receives (the per-step displacement that
// simulators apply is not limited).
struct VelocityConfig {
  double max_linear_m_s = 0.5;     // forward speed limit, m/s
  double max_angular_rad_s = 1.5;  // yaw-rate limit, rad/s
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("max_linear_m_s", max_linear_m_s, "forward speed limit, m/s");
    v("max_angular_rad_s", max_angular_rad_s, "yaw-rate limit, rad/s");
  }
};

struct NavigatorConfig {
  ControllerKind controller = ControllerKind::kTango;
  GoalSourceKind goal_source = GoalSourceKind::kTopological;
  // The robot camera: its mount height above the floor (the BEV's floor; tango.bev's
  // camera_height_m is replaced by it) and depth range, and the size and hfov of frames
  // that come without their own intrinsics.
  CameraConfig camera;
  perception::PerceptionConfig perception = perception::perceptionPreset(perception::Backend::kClassical);  // live-frame back-ends
  topomap::TopologicalGoalConfig topological;  // localiser and planner (topological source)
  topomap::GtMetricConfig gt_metric;           // gt-metric goal masks
  control::TangoControllerConfig tango;        // TANGO controller; time_delta_s is also the step time of
                                               // frames without timestamps
  control::RoboHopConfig robohop;              // RoboHop controller (controller = robohop)
  VelocityConfig velocity;
  LostRecoveryConfig lost_recovery;  // turn in place after a lost stretch (lost_recovery.hpp)
  double arrive_distance_m = 1.0;  // arrived: the goal object seen at most this far, planar depth, metres

  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("controller", controller, "local controller");
    v("goal_source", goal_source, "where the per-step goal mask comes from");
    v("camera", camera, "robot camera (mount height, depth range, default intrinsics)");
    v("perception", perception, "live-frame back-ends: segmenter, depth, traversability");
    v("topological", topological, "localiser and planner (docs/reference.md §8-9)");
    v("gt_metric", gt_metric, "gt-metric goal masks (docs/reference.md §10.1)");
    v("tango", tango, "TANGO controller (docs/reference.md §11)");
    v("robohop", robohop, "RoboHop controller (docs/reference.md §12)");
    v("velocity", velocity, "velocity command limits");
    v("lost_recovery", lost_recovery, "turn in place after a lost stretch");
    v("arrive_distance_m", arrive_distance_m, "arrived when the goal object is this close by depth, metres");
  }
};

// `base` (e.g. a map's perception and camera), then `path` (YAML, empty = none), then
// `overrides` ("key=value"); validated. tango::Error naming the bad key or value.
NavigatorConfig loadNavigatorConfig(NavigatorConfig base, const std::string& path,
                                    const std::vector<std::string>& overrides);

}  // namespace tango::nav
