#pragma once
// Everything `tango eval` runs with. configs/tango.yaml holds the paper's settings; YAML
// and `--set key=value` override these defaults (one field list, core/config.hpp).
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "core/config_key.hpp"
#include "core/enum_names.hpp"
#include "eval/eval_modes.hpp"
#include "nav/lost_recovery.hpp"
#include "nav/nav_modes.hpp"
#include "perception/perception_config.hpp"
#include "sim/difficulty.hpp"
#include "sim/renderer.hpp"
#include "topomap/gt_metric.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::eval {

struct EvalConfig {
  std::vector<nav::ControllerKind> controllers{nav::ControllerKind::kRoboHop, nav::ControllerKind::kTango};
  std::vector<nav::GoalSourceKind> goal_sources{nav::GoalSourceKind::kGtMetric};
  std::vector<sim::Difficulty> difficulties{sim::Difficulty::kEasy, sim::Difficulty::kHard, sim::Difficulty::kFull};
  std::vector<GoalKind> goals{GoalKind::kTeach};
  int max_steps = 500;
  double success_distance_m = 1.0;  // geodesic, checked before every step and after the last
  int threads = 0;                  // 0 = all cores
  std::string scenes_root;          // mesh/HM3D datasets: folder their scene paths are relative to
                                    // ("" = the one dataset.json names)
  bool pictures = true;             // per-run top-down PNG with the trajectory
  int record_episodes = 0;          // record per-step panels + MP4 for this many episodes
  std::vector<std::string> record_ids;  // ... and for these episodes (ids)
  bool record_failures = false;     // ... and for every run that does not succeed (run again to record it)
  bool trajectories = false;        // per-step CSV of every run (trajectory_csv.hpp)
  StartImage start_image = StartImage::kKnown;  // no-gt: known = the start pose's nearest teach image seeds the localiser
                                      // (the reference's setup); unknown = not given (as on a real robot)
  perception::Backend perception_preset = perception::Backend::kClassical;  // no-gt back-ends
  perception::PerceptionConfig perception = perception::perceptionPreset(perception_preset);  // after the preset
  control::TangoControllerConfig tango;
  control::RoboHopConfig robohop;
  topomap::MapBuildConfig map;
  topomap::TopologicalGoalConfig topological;
  topomap::GtMetricConfig gt_metric;
  nav::LostRecoveryConfig lost_recovery;  // no-gt: turn in place after a lost stretch
  sim::RenderConfig render;

  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("controllers", controllers, "controllers to run");
    v("goal_sources", goal_sources, "goal sources to run");
    v("difficulties", difficulties, "start distances: easy (3 m), hard (5 m), full (teach start)");
    v("goals", goals, "goal kinds: teach (end of the teach run), alt (seen but unvisited)");
    v("max_steps", max_steps, "step budget per episode");
    v("success_distance_m", success_distance_m, "success radius, geodesic metres");
    v("threads", threads, "worker threads (0 = all cores)");
    v("scenes_root", scenes_root, "mesh/HM3D datasets: folder holding their scenes (empty = as dataset.json says)");
    v("pictures", pictures, "write a top-down picture per run");
    v("record_episodes", record_episodes, "record step panels and an MP4 for this many episodes");
    v("record_ids", record_ids, "record step panels and an MP4 for the runs of these episodes");
    v("record_failures", record_failures, "record step panels and an MP4 for every run that fails");
    v("trajectories", trajectories, "write each run's per-step trajectory CSV");
    v("start_image", start_image, "no-gt start: known (teach image given to the localiser) or unknown");
    v("perception_preset", perception_preset, "no-gt perception preset");
    v("perception", perception, "no-gt perception back-ends (edits the preset)");
    v("tango", tango, "TANGO controller (docs/reference.md §11)");
    v("robohop", robohop, "RoboHop controller (docs/reference.md §12)");
    v("map", map, "map building for gt-topological and no-gt (docs/reference.md §7)");
    v("topological", topological, "localiser and planner (docs/reference.md §8-9)");
    v("gt_metric", gt_metric, "gt-metric goal masks (docs/reference.md §10.1)");
    v("lost_recovery", lost_recovery, "turn in place after a lost stretch (the Navigator's)");
    v("render", render, "simulator shading");
  }
};

// Loads `path` (empty = defaults) and applies `overrides` ("key=value"); the perception
// preset is applied first so that `perception.*` keys edit it.
EvalConfig loadEvalConfig(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace tango::eval
