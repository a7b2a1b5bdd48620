#pragma once
// The TANGO local controller (docs/reference.md §11): BEV traversability from metric depth and a
// traversable mask → safety margin → cost map → grid Dijkstra to the farthest point of the
// least-cost goal region → smoothed path → PID on its first heading, at a fixed speed.
// Without a usable path it hands over to RoboHop servoing (auto-switch, docs/reference.md §11.8).
//
// A per-episode object (PID state); cheap to construct; not thread-safe (it reuses its
// scratch buffers, so steady-state steps allocate little and plan without allocating).
#include "control/control_types.hpp"
#include "control/controller_config.hpp"
#include "control/grid_planner.hpp"
#include "control/pid.hpp"
#include "core/camera.hpp"

namespace tango::control {

// The intrinsics the controller should use for `camera`: the reference's (fy from hfov,
// cx = W/2) when reference_compat, else square pixels (Intrinsics::fromConfig).
Intrinsics controllerIntrinsics(const CameraConfig& camera, bool reference_compat);

class TangoController {
 public:
  // tango::Error if the config is invalid or the intrinsics are not a camera.
  TangoController(TangoControllerConfig config, const Intrinsics& intrinsics);

  // One step. tango::Error on bad input: empty images, wrong types, sizes that differ from
  // each other or from the intrinsics, NaN / inf / negative depth, non-finite costs.
  ControlOutput step(const ControlInput& input);

  void reset();  // new episode: clears the PID state
  // Another camera (a new resolution or calibration) from the next step on; the PID
  // state is kept. tango::Error if the intrinsics are not a camera.
  void setIntrinsics(const Intrinsics& intrinsics);
  const TangoControllerConfig& config() const { return config_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }

 private:
  TangoControllerConfig config_;
  Intrinsics intrinsics_;
  BevRays rays_;
  GridPlanner planner_;
  Pid pid_;
};

}  // namespace tango::control
