#pragma once
// Settings of the local controllers. Defaults are the reference's evaluation values
// (docs/reference.md §11, §12, §16); `reference_compat` switches from our fixed behaviour to the
// reference's, quirks included (docs/controller.md lists each difference).
#include "control/bev.hpp"
#include "core/config_key.hpp"

namespace tango::control {

// RoboHop segment servoing (paper Eq. 1, docs/reference.md §12).
struct RoboHopConfig {
  double gain = 1.0;               // yaw = gain * weighted x offset / (W/2), rad per step (paper: 0.4)
  double tau = 5.0;                // softmax temperature on min-max normalised costs
  double v_m = 0.05;               // forward displacement per step, metres
  double outlier_cost = 99.0;      // segments with cost >= this are unknown (not inliers)
  double degenerate_yaw_rad = -0.1;  // <= 1 inlier: turn (reference: 0.1 rad to the left)
  double degenerate_v_m = 0.0;       // <= 1 inlier: forward displacement (reference: 0)

  void validate(const ConfigKey& key = {}) const;  // throws tango::Error "robohop.gain = nan: expected finite"
  template <class V>
  void visit(V&& v) {
    v("gain", gain, "yaw gain G (rad per step at the image edge)");
    v("tau", tau, "softmax temperature on normalised path lengths");
    v("v_m", v_m, "forward displacement per step, metres");
    v("outlier_cost", outlier_cost, "path lengths >= this are unknown");
    v("degenerate_yaw_rad", degenerate_yaw_rad, "yaw when <= 1 segment has a known cost (> 0 = right)");
    v("degenerate_v_m", degenerate_v_m, "forward displacement when <= 1 segment has a known cost");
  }
};

// The TANGO controller's fallback (docs/reference.md §11.8): gain 1, tau 10 (the reference's tao=5 is
// commented out), 0.01 m per step whatever RoboHop returns.
RoboHopConfig tangoFallbackPreset();

struct TangoControllerConfig {
  BevConfig bev;                  // grid, margin, cost map
  double v_m = 0.05;              // forward displacement per step on a TANGO path, metres
  double kp = 0.25;               // heading PID gains (docs/reference.md §11.7)
  double ki = 0.0;
  double kd = 0.0;
  double time_delta_s = 0.1;      // PID time step (only the zero-gain terms use it)
  int path_stride = 5;            // keep every n-th path cell before smoothing
  int spline_samples = 20;        // samples of the smoothed path
  int min_free_cells = 10;        // plan only if more eroded free cells than this remain
  bool auto_switch = true;        // hand over to RoboHop without a TANGO path (off: tango-noswitch)
  RoboHopConfig fallback = tangoFallbackPreset();  // the RoboHop fallback's settings
  // Reproduce the reference bit for bit where it is well defined: reference intrinsics,
  // Y > 0 filter, wrapped near rows, truncated goal cell, mixed tie indices, networkx edge
  // weights, squared-distance spline parameter and no spline below 4 points, unnormalised
  // equal RoboHop weights and image centre W//2.
  bool reference_compat = false;

  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("bev", bev, "bird's-eye-view grid and cost map");
    v("v_m", v_m, "forward displacement per step on a TANGO path, metres");
    v("kp", kp, "heading PID proportional gain");
    v("ki", ki, "heading PID integral gain");
    v("kd", kd, "heading PID derivative gain");
    v("time_delta_s", time_delta_s, "PID time step, seconds");
    v("path_stride", path_stride, "keep every n-th path cell before the spline");
    v("spline_samples", spline_samples, "samples of the smoothed path");
    v("min_free_cells", min_free_cells, "plan only if more eroded free cells remain");
    v("auto_switch", auto_switch, "fall back to RoboHop servoing without a TANGO path");
    v("fallback", fallback, "RoboHop fallback settings");
    v("reference_compat", reference_compat, "reproduce the reference controller bit for bit");
  }
};

}  // namespace tango::control
