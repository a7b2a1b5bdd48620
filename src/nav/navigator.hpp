#pragma once
// The navigation loop as a library: one step() per camera frame runs perception →
// localisation → goal mask → depth / traversability → local controller and returns the
// command with everything that decided it. A robot, habitat-sim or tango's own
// simulator (eval::EpisodeRunner) drives it the same way:
//
//   auto map = nav::NavMap::load("map/");                       // features extracted once
//   nav::Navigator navigator(config, map, nav::NavGoal::stored());
//   for (;;) {
//     nav::NavStep s = navigator.step({rgb, nav::ColorOrder::kBgr, depth_mm, stamp_s});
//     base.drive(s.velocity.linear_m_s, s.velocity.angular_rad_s);
//     if (s.arrived) break;
//   }
//
// Not thread-safe (one Navigator per robot); the NavMap may be shared.
#include <memory>
#include <optional>

#include "control/control_types.hpp"
#include "core/categories.hpp"
#include "nav/goal_source.hpp"
#include "nav/local_controller.hpp"
#include "nav/lost_recovery.hpp"
#include "nav/nav_config.hpp"
#include "nav/nav_frame.hpp"
#include "nav/nav_goal.hpp"
#include "nav/nav_map.hpp"
#include "nav/nav_perception.hpp"
#include "nav/velocity.hpp"
#include "perception/segments.hpp"
#include "topomap/goal_mask.hpp"

namespace tango::nav {

struct NavStep {
  Command displacement;      // this step's motion: v_m metres along the heading, yaw_rad > 0 = turn right
                             // (what a simulator stepping at a fixed rate applies)
  VelocityCommand velocity;  // the same over dt_s, limited (what a robot base receives)
  double dt_s = 0.0;         // step time: since the previous frame's timestamp, else tango.time_delta_s
  LocalizationStatus localization = LocalizationStatus::kLocalized;
  std::optional<int> image;            // teach-image estimate (topological source)
  // How sure the localiser is of it: the filter's belief within ±2 images of the estimate
  // (topological source; docs/topomap.md). Low after unmatched steps and at an unknown start.
  std::optional<double> confidence;
  std::optional<int> path_length;      // graph path length to the goal from the nearest seen map object
  std::optional<double> goal_distance_m;  // median depth of the goal when it is seen (GoalStep::goal_pixels)
  bool arrived = false;  // localised at the goal image with the goal within arrive_distance_m
  // What decided the command (debug products).
  control::ControlOutput control;  // acting controller and its reason, BEV, cost map, path, RoboHop weights
  perception::Segments segments;   // the view's segments (topological source; empty otherwise)
  topomap::GoalMask goal;          // per-pixel goal costs (>= 99 unknown) and per-segment costs
  cv::Mat depth;                   // CV_32FC1 metres in use (0 = none); shares the frame's depth memory
                                   // when that needed no conversion
  cv::Mat traversable;             // CV_8UC1, 1 = traversable
};

// Simulator knowledge and shared state a Navigator may be given; pointers are not owned
// and must outlive it.
struct NavContext {
  const InstanceCategories* categories = nullptr;  // gt back-ends, gt goal sources, category goals
  GeodesicOracle* geodesic = nullptr;              // gt-metric
  std::shared_ptr<const NavPerception> perception = nullptr;  // made for config.camera, shared between Navigators
};

class Navigator {
 public:
  // `map` may be null for gt-metric. tango::Error on an invalid config, a goal source
  // whose needs are missing (NavContext, map) or a goal that is not in the map.
  Navigator(NavigatorConfig config, std::shared_ptr<const NavMap> map, const NavGoal& goal, NavContext context = {},
            std::optional<int> start_image = std::nullopt);

  // One step. tango::Error on a bad frame (NavFrame, frameObservation) or a timestamp that
  // is not after the previous one; the Navigator stays usable.
  NavStep step(const NavFrame& frame);

  // A new episode towards the same goal: localiser history, PID and clock restart.
  // `start_image` seeds the localiser (none: the first step searches the whole map).
  void reset(std::optional<int> start_image = std::nullopt);
  // A new goal on the same map (no feature is extracted again); resets as reset() does.
  void setGoal(const NavGoal& goal, std::optional<int> start_image = std::nullopt);

  const NavigatorConfig& config() const { return config_; }
  const NavGoal& goal() const { return goal_; }
  // The goal in the map (none without a map).
  const std::optional<ResolvedGoal>& resolvedGoal() const { return resolved_; }

 private:
  void useCamera(const std::optional<Intrinsics>& intrinsics);
  double stepTime(const std::optional<double>& timestamp_s);

  NavigatorConfig config_;
  std::shared_ptr<const NavMap> map_;
  NavContext context_;
  NavGoal goal_;
  std::optional<ResolvedGoal> resolved_;
  std::unique_ptr<GoalSource> source_;
  std::unique_ptr<LocalController> controller_;
  std::shared_ptr<const NavPerception> perception_;
  std::optional<Intrinsics> frame_intrinsics_;  // of the last frame (none: the config camera's)
  Intrinsics intrinsics_;                       // physical intrinsics of the current camera
  std::optional<double> last_timestamp_s_;
  LostRecovery recovery_;
};

// The median of `depth` (CV_32FC1, 0 = none) over the nonzero pixels of `mask`; none when
// no such pixel has depth.
std::optional<double> medianDepth(const cv::Mat& depth, const cv::Mat& mask);

}  // namespace tango::nav
