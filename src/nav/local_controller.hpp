#pragma once
// The local controller behind one interface (TANGO with or without the RoboHop fallback,
// RoboHop alone); makeLocalController switches on the config's controller.
#include <memory>

#include "control/control_types.hpp"
#include "core/camera.hpp"
#include "nav/nav_config.hpp"

namespace tango::nav {

class LocalController {
 public:
  virtual ~LocalController() = default;
  // One step (ControlInput::dt_s is the step time); tango::Error on bad input.
  virtual control::ControlOutput step(const control::ControlInput& input) = 0;
  virtual void reset() = 0;                                   // new episode
  virtual void setIntrinsics(const Intrinsics& intrinsics) = 0;  // another camera from the next step on
};

// TANGO: config.tango with auto_switch for `tango` (off for `tango-noswitch`) and the BEV
// floor at config.camera.height_m; RoboHop: config.robohop.
std::unique_ptr<LocalController> makeLocalController(const NavigatorConfig& config, const Intrinsics& intrinsics);

}  // namespace tango::nav
