#pragma once
// `tango eval --trajectories`: each run's per-step trajectory as CSV,
// OUT/trajectories/<episode>/<run>.csv (docs/results_format.md lists the columns). One
// row per step with the pose before it and what happened in it, then one last row with
// the final pose and empty step fields.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tango::eval {

struct TrajectoryStep {
  Pose pose;                      // before the step (world frame, metres; yaw about +y, 0 = facing -z)
  double forward_m = 0;           // commanded displacement along the heading
  double turn_rad = 0;            // commanded heading change, > 0 = turn right
  bool collided = false;          // the navmesh stopped or slid the move
  std::string controller;         // acting controller (tango, robohop, ...)
  std::string localization;       // localiser status (topological goal sources; "" = none)
  std::optional<int> teach_image;  // localised teach image, when the localiser has an estimate
  std::optional<double> confidence;  // the localiser's confidence in it, [0, 1]
  std::optional<int> nearest_teach_image;  // the truth it is scored against (nearestTeachPose)
};

inline constexpr const char* kTrajectoryCsvHeader =
    "step,x,y,z,yaw_rad,forward_m,turn_rad,collided,controller,localization,teach_image,confidence,"
    "nearest_teach_image";

// The CSV text: header, one row per step, the final pose. tango::Error on non-finite
// numbers or a controller/status name with a comma, quote or newline.
std::string trajectoryCsv(const std::vector<TrajectoryStep>& steps, const Pose& final_pose);

// Writes trajectoryCsv() atomically (temp file + rename), creating the folder.
void writeTrajectoryCsv(const std::filesystem::path& path, const std::vector<TrajectoryStep>& steps,
                        const Pose& final_pose);

}  // namespace tango::eval
