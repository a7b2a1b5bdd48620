#include "nav/local_controller.hpp"

#include "control/robohop_controller.hpp"
#include "control/tango_controller.hpp"
#include "core/error.hpp"

namespace tango::nav {
namespace {

class TangoLocalController final : public LocalController {
 public:
  TangoLocalController(const control::TangoControllerConfig& config, const Intrinsics& intrinsics)
      : controller_(config, intrinsics) {}
  control::ControlOutput step(const control::ControlInput& input) override { return controller_.step(input); }
  void reset() override { controller_.reset(); }
  void setIntrinsics(const Intrinsics& intrinsics) override { controller_.setIntrinsics(intrinsics); }

 private:
  control::TangoController controller_;
};

class RoboHopLocalController final : public LocalController {
 public:
  RoboHopLocalController(const control::RoboHopConfig& config, bool reference_compat)
      : controller_(config, reference_compat) {}
  control::ControlOutput step(const control::ControlInput& input) override { return controller_.step(input); }
  void reset() override {}                         // stateless
  void setIntrinsics(const Intrinsics&) override {}  // works in pixels

 private:
  control::RoboHopController controller_;
};

}  // namespace

std::unique_ptr<LocalController> makeLocalController(const NavigatorConfig& config, const Intrinsics& intrinsics) {
  switch (config.controller) {
    case ControllerKind::kTango:
    case ControllerKind::kTangoNoSwitch: {
      control::TangoControllerConfig tango = config.tango;
      tango.auto_switch = config.controller == ControllerKind::kTango;
      tango.bev.camera_height_m = config.camera.height_m;  // the BEV's floor is where the robot's camera says
      return std::make_unique<TangoLocalController>(tango, intrinsics);
    }
    case ControllerKind::kRoboHop:
      return std::make_unique<RoboHopLocalController>(config.robohop, config.tango.reference_compat);
  }
  fail("controller {}: not built into this tango", enumName(config.controller));
}

}  // namespace tango::nav
