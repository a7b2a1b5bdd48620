// `tango control step`: one controller step on saved inputs (a robot's or simulator's
// logs): prints the command, the acting controller and the debug summary, optionally
// writes the BEV / cost-map / path picture.
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "control/control_io.hpp"
#include "control/controller_vis.hpp"
#include "control/tango_controller.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"

namespace tango::app {
namespace {

struct StepOptions {
  std::string depth, traversable, goal_mask, segments, picture, config;
  std::vector<std::string> overrides;
  double hfov_deg = 120.0;
  double depth_scale = 0.001;
  bool reference_compat = false;
  bool no_switch = false;
  bool json = false;
};

void runStep(const StepOptions& o) {
  control::TangoControllerConfig config;
  if (!o.config.empty()) loadYamlFile(config, o.config);
  applyOverrides(config, o.overrides);
  if (o.reference_compat) config.reference_compat = true;
  if (o.no_switch) config.auto_switch = false;

  control::ControlInput in;
  in.depth = control::loadControlArray(o.depth, control::ArrayKind::kDepth, o.depth_scale);
  in.traversable = control::loadControlArray(o.traversable, control::ArrayKind::kTraversable);
  in.goal_mask = control::loadControlArray(o.goal_mask, control::ArrayKind::kGoalMask);
  if (!o.segments.empty()) control::loadSegmentsInput(o.segments, in);

  CameraConfig camera;
  camera.hfov_deg = o.hfov_deg;
  camera.width = in.depth.cols;
  camera.height = in.depth.rows;
  control::TangoController controller(config, control::controllerIntrinsics(camera, config.reference_compat));
  const control::ControlOutput out = controller.step(in);
  if (!o.picture.empty()) {
    cv::Mat bgr;
    cv::cvtColor(control::renderControlDebug(out, config.bev), bgr, cv::COLOR_RGB2BGR);
    writeImageAtomic(o.picture, bgr);
  }
  const std::string text = o.json ? control::controlOutputJson(out) + "\n" : control::controlOutputText(out);
  std::fputs(text.c_str(), stdout);
}

CommandRegistrar reg("control", [](CLI::App& app) {
  auto* group = app.add_subcommand("control", "local controllers (TANGO BEV planner, RoboHop servoing)");
  group->require_subcommand(1);
  auto* step = group->add_subcommand("step", "run one TANGO controller step on saved inputs");
  auto o = std::make_shared<StepOptions>();
  step->add_option("--depth", o->depth, "metric depth: .npy float (m), 16-bit PNG (mm) or float TIFF")->required();
  step->add_option("--traversable", o->traversable, "traversable mask: .npy bool/uint8 or PNG, nonzero = floor")
      ->required();
  step->add_option("--goal-mask", o->goal_mask, "per-pixel path-length costs (99 = unknown): .npy, PNG or TIFF")
      ->required();
  step->add_option("--segments", o->segments,
                   "RoboHop input: (N,3) float .npy or text 'cost x y' per segment, or an instance-id image");
  step->add_option("--hfov", o->hfov_deg, "horizontal field of view, degrees")->capture_default_str();
  step->add_option("--depth-scale", o->depth_scale, "metres per unit of 16-bit depth")->capture_default_str();
  step->add_flag("--reference-compat", o->reference_compat, "reproduce the reference controller bit for bit");
  step->add_flag("--no-switch", o->no_switch, "disable the RoboHop fallback (tango-noswitch)");
  step->add_option("--config", o->config, "YAML file with controller settings");
  step->add_option("--set", o->overrides, "override a setting, e.g. --set bev.robot_height_m=0.8");
  step->add_option("--picture", o->picture, "write the BEV / cost map / path picture (.png)");
  step->add_flag("--json", o->json, "print the summary as JSON");
  step->callback([o] { runStep(*o); });
});

}  // namespace
}  // namespace tango::app
