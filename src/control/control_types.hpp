#pragma once
// What the local controllers take and give each step. Camera frame: x right, y down,
// z forward; pixel (row r, col c) has image coordinates u = c, v = r.
#include <optional>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "control/bev.hpp"
#include "control/goal_point.hpp"
#include "control/path_smoothing.hpp"
#include "core/geometry.hpp"

namespace tango::control {

// One query segment as RoboHop sees it (docs/reference.md §9.4 item 6): its path-length cost and
// centroid pixel (x = col, y = row). cost >= outlier_cost (99) = unknown.
struct SegmentCost {
  double cost = 0.0;
  double x = 0.0;
  double y = 0.0;
};

struct ControlInput {
  cv::Mat depth;        // CV_32FC1 planar depth, metres, 0 = no hit (NaN, inf, < 0 are errors)
  cv::Mat traversable;  // CV_8UC1, nonzero = traversable floor
  cv::Mat goal_mask;    // CV_32FC1 per-pixel path-length cost, >= 99 = unknown
  // RoboHop's segments. If empty: from `instances` (CV_32SC1, one segment per id, cost at
  // its first pixel, docs/reference.md §12.1) when given, else the goal mask's 4-connected
  // regions of equal value.
  std::optional<std::vector<SegmentCost>> segments;
  cv::Mat instances;
  // Seconds since the previous step, for the heading PID; 0 = the config's time_delta_s.
  double dt_s = 0.0;
};

enum class ActingController { kTango, kRoboHop, kNone };

// Why the step ended as it did (eval counts these).
enum class StepReason {
  kTangoPath,         // TANGO planned and steered
  kTooFewFreeCells,   // <= min_free_cells free cells after erosion (docs/reference.md §11.8 (a))
  kPathTooShort,      // goal cell = start cell, path of <= 1 cell (docs/reference.md §11.8 (b))
  kGoalWithoutDepth,  // fixed mode: the farthest goal pixel has no depth
  kRoboHopOnly,       // the RoboHop controller alone
  kLostTurn,          // no controller: the Navigator turns in place after a lost stretch (nav/lost_recovery.hpp)
};

const char* toString(ActingController acting);
const char* toString(StepReason reason);

struct RoboHopDebug {
  std::vector<SegmentCost> segments;  // what RoboHop was given
  std::vector<double> weights;        // per segment (0 for outliers)
  int inliers = 0;
  bool degenerate = false;            // <= 1 inlier
  double x_offset_px = 0.0;           // weighted horizontal offset from the image centre
};

struct TangoDebug {
  bool reference_compat = false;  // which geometry the path coordinates use
  BevGrids bev;              // free / occupied, docs/reference.md §11.2
  cv::Mat eroded;            // CV_8UC1 after the safety margin
  cv::Mat cost;              // CV_32FC1 planning cost (C - min C); empty when not planned
  int free_cells = 0;        // sum of `eroded`
  GoalPoint goal;
  BevCell start;
  std::vector<BevCell> cells;  // planned grid path, start first (empty when not planned)
  SmoothedPath path;
  double theta_target_rad = 0.0;  // heading of the second smoothed sample
};

struct ControlOutput {
  Command command;  // v_m per step, yaw_rad > 0 = turn right
  ActingController acting = ActingController::kNone;
  StepReason reason = StepReason::kTangoPath;
  bool fallback_allowed = true;  // auto_switch
  TangoDebug tango;              // filled by the TANGO controller
  RoboHopDebug robohop;          // filled when RoboHop acted
};

}  // namespace tango::control
