// `tango navigate`: the Navigator over a folder of frames as a robot would receive them
// (a replay of a recorded run), one JSON line per frame; thin over nav/.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/error.hpp"
#include "core/frame_folder.hpp"
#include "core/progress.hpp"
#include "nav/frame_replay.hpp"
#include "nav/navigator.hpp"

namespace tango::app {
namespace {

struct NavigateOptions {
  std::string map, goal, frames, depth, out, config_file;
  std::vector<double> camera;  // fx, fy, cx, cy
  std::optional<double> hfov_deg, camera_height_m, rate_hz;
  std::optional<int> start_image;
  std::optional<std::string> controller, perception;
  std::vector<std::string> overrides;
  bool panels = false, quiet = false;
};

void runNavigate(const NavigateOptions& o) {
  require(o.camera.empty() || !o.hfov_deg, "give --camera fx,fy,cx,cy or --hfov DEG, not both");
  const auto map = nav::NavMap::load(o.map);
  const std::vector<std::filesystem::path> files = listFrameFiles(o.frames);
  const cv::Mat first = readRgbFile(files.front());

  // Defaults: the back-ends and camera the map was built with, at the frames' size.
  nav::NavigatorConfig base;
  base.perception = o.perception ? perception::perceptionPreset(*o.perception) : map->map().meta.perception;
  base.camera = map->map().meta.camera;
  base.camera.width = first.cols;
  base.camera.height = first.rows;
  if (o.hfov_deg) base.camera.hfov_deg = *o.hfov_deg;
  if (o.camera_height_m) base.camera.height_m = *o.camera_height_m;
  nav::ReplayOptions replay;
  if (!o.camera.empty()) {
    replay.intrinsics = Intrinsics{o.camera[0], o.camera[1], o.camera[2], o.camera[3], first.cols, first.rows};
    nav::validateIntrinsics(*replay.intrinsics, first.cols, first.rows, "--camera");
    base.camera = nav::cameraWithIntrinsics(base.camera, *replay.intrinsics);
  }
  if (o.controller) base.controller = parseEnum<nav::ControllerKind>(*o.controller);
  const nav::NavigatorConfig config = nav::loadNavigatorConfig(base, o.config_file, o.overrides);

  nav::Navigator navigator(config, map, nav::parseNavGoal(o.goal), {}, o.start_image);
  replay.frames = o.frames;
  replay.depth = o.depth;
  replay.rate_hz = o.rate_hz;
  replay.panels = o.panels;
  ProgressBar bar(files.size(), "navigate", !o.quiet);
  const nav::ReplaySummary s = nav::replayFrames(navigator, replay, o.out, [&] { bar.tick(); });
  bar.finish();
  const auto& goal = navigator.resolvedGoal();
  std::printf("%d frames, goal node %d (teach image %d), %s\nwrote %s/steps.jsonl%s\n", s.frames,
              goal ? goal->node : -1, goal ? goal->image : -1,
              s.first_arrived ? fmt::format("arrived at frame {}", *s.first_arrived).c_str() : "not arrived",
              o.out.c_str(), o.panels ? " and panels/" : "");
}

const CommandRegistrar kRegistrar("navigate", [](CLI::App& app) {
  auto o = std::make_shared<NavigateOptions>();
  auto* nav = app.add_subcommand("navigate", "run the Navigator over a folder of frames, one JSON line per frame");
  nav->add_option("--map", o->map, "map folder (tango map build)")->required();
  nav->add_option("--goal", o->goal,
                  "map | node:N | image:I,pixel:ROW,COL | image:I,mask:PNG | category:NAME | instance:ID")
      ->required();
  nav->add_option("--frames", o->frames, "folder of PNG / JPG frames, in natural order")->required();
  nav->add_option("--depth", o->depth, "depth files of the same names (.npy m or mm, 16-bit .png mm, .tif)");
  nav->add_option("--camera", o->camera, "frame intrinsics fx,fy,cx,cy in pixels")->delimiter(',')->expected(4);
  nav->add_option("--hfov", o->hfov_deg, "horizontal field of view, degrees (default: the map's)");
  nav->add_option("--camera-height", o->camera_height_m, "camera height above the floor, metres (default: the map's)");
  nav->add_option("--start-image", o->start_image, "teach image the run starts near (default: unknown, search all)");
  nav->add_option("--rate", o->rate_hz, "frame rate, Hz: frame i is at i / rate s (default: tango.time_delta_s apart)");
  nav->add_option("--controller", o->controller,
                  withDefault(withChoices<nav::ControllerKind>("local controller"), nav::NavigatorConfig{}.controller))
      ->check(enumCheck<nav::ControllerKind>());
  nav->add_option("--perception", o->perception,
                  withChoices<perception::Backend>("live-frame back-ends preset") + " (default: the map's)")
      ->check(enumCheck<perception::Backend>());
  nav->add_option("--config", o->config_file, "YAML navigator settings (tango.yaml-style keys: tango:, robohop:, ...)");
  nav->add_option("--set", o->overrides, "override a setting: key=value (e.g. arrive_distance_m=0.8)");
  nav->add_flag("--panels", o->panels, "write a step panel per frame to OUT/panels/");
  nav->add_flag("-q,--quiet", o->quiet, "no progress bar");
  nav->add_option("--out", o->out, "output folder (steps.jsonl, panels/)")->required();
  nav->callback([o] { runNavigate(*o); });
});

}  // namespace
}  // namespace tango::app
