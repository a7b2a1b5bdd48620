#include "control/tango_controller.hpp"

#include <cmath>

#include "control/cost_map.hpp"
#include "control/robohop_controller.hpp"
#include "core/error.hpp"

namespace tango::control {

const char* toString(ActingController acting) {
  switch (acting) {
    case ActingController::kTango: return "tango";
    case ActingController::kRoboHop: return "robohop";
    case ActingController::kNone: return "none";
  }
  return "?";
}

const char* toString(StepReason reason) {
  switch (reason) {
    case StepReason::kTangoPath: return "tango_path";
    case StepReason::kTooFewFreeCells: return "too_few_free_cells";
    case StepReason::kPathTooShort: return "path_too_short";
    case StepReason::kGoalWithoutDepth: return "goal_without_depth";
    case StepReason::kRoboHopOnly: return "robohop_only";
    case StepReason::kLostTurn: return "lost_turn";
  }
  return "?";
}

Intrinsics controllerIntrinsics(const CameraConfig& camera, bool reference_compat) {
  CameraConfig c = camera;
  c.reference_intrinsics = c.reference_intrinsics || reference_compat;
  return Intrinsics::fromConfig(c);
}

TangoController::TangoController(TangoControllerConfig config, const Intrinsics& intrinsics)
    : config_(std::move(config)),
      intrinsics_(intrinsics),
      pid_(PidGains{config_.kp, config_.ki, config_.kd, 0.0}) {
  config_.validate();
  rays_ = bevRays(intrinsics_, config_.reference_compat);
}

void TangoController::reset() { pid_.reset(); }

void TangoController::setIntrinsics(const Intrinsics& intrinsics) {
  rays_ = bevRays(intrinsics, config_.reference_compat);  // validates before anything changes
  intrinsics_ = intrinsics;
}

ControlOutput TangoController::step(const ControlInput& input) {
  const bool compat = config_.reference_compat;
  const BevConfig& bev = config_.bev;
  require(std::isfinite(input.dt_s) && input.dt_s >= 0.0, "controller step: dt_s = {}: expected >= 0 seconds",
          input.dt_s);
  ControlOutput out;
  out.fallback_allowed = config_.auto_switch;
  TangoDebug& dbg = out.tango;
  dbg.reference_compat = compat;

  projectToBev(input.depth, input.traversable, rays_, bev, compat, dbg.bev);  // validates depth
  dbg.goal = computeGoalPoint(input.depth, input.goal_mask, intrinsics_, bev, compat, config_.fallback.outlier_cost);
  dbg.start = {0, bev.cols() / 2};
  dbg.free_cells = erodeGrid(dbg.bev.free, bev.erosion_cells, dbg.eroded);

  StepReason reason = StepReason::kTooFewFreeCells;
  if (dbg.free_cells > config_.min_free_cells) {
    costFromEroded(dbg.eroded, bev.blur_cells, bev.cost_scale, dbg.cost);
    if (!compat && !dbg.goal.has_depth) {
      reason = StepReason::kGoalWithoutDepth;
    } else {
      const EdgeCostRule rule = compat ? EdgeCostRule::kReferenceLowerIndex : EdgeCostRule::kEnteredCell;
      dbg.cells = planner_.plan(dbg.cost, dbg.start, dbg.goal.cell, rule);
      if (dbg.cells.size() > 1) {
        smoothPath(dbg.cells, bev, config_.path_stride, config_.spline_samples, compat, dbg.path);
        dbg.theta_target_rad = dbg.path.poses[1].heading_rad;
        const double dt = input.dt_s > 0.0 ? input.dt_s : config_.time_delta_s;
        const double theta = pid_.control(dbg.theta_target_rad, dbg.path.poses[0].heading_rad, dt);
        out.command = {config_.v_m, theta};
        out.acting = ActingController::kTango;
        out.reason = StepReason::kTangoPath;
        return out;
      }
      reason = StepReason::kPathTooShort;
    }
  }
  out.reason = reason;
  if (!config_.auto_switch) {
    // tango-noswitch: no steering signal this step; keep driving straight at the TANGO speed.
    out.acting = ActingController::kNone;
    out.command = {config_.v_m, 0.0};
    return out;
  }
  out.acting = ActingController::kRoboHop;
  out.command = roboHopCommand(roboHopSegments(input), input.goal_mask.cols, config_.fallback, compat, out.robohop);
  return out;
}

}  // namespace tango::control
