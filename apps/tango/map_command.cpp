// `tango map build` and `tango map show`: thin over topomap/.
#include <spdlog/spdlog.h>

#include <optional>
#include <opencv2/imgproc.hpp>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/atomic_file.hpp"
#include "core/camera.hpp"
#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "core/progress.hpp"
#include "teach_source.hpp"
#include "topomap/image_folder.hpp"
#include "topomap/map_drawing.hpp"
#include "topomap/map_io.hpp"
#include "topomap/map_settings.hpp"

namespace tango::app {
namespace {

struct BuildArgs {
  std::string episode, images, depth, out, config_file;
  std::optional<std::string> perception;
  std::vector<double> camera;  // fx, fy, cx, cy
  std::optional<double> hfov_deg;
  std::optional<int> window;
  std::vector<std::string> overrides;
  bool quiet = false;
};

struct ShowArgs {
  std::string map, out;
  topomap::MapDrawConfig config;
};

topomap::TeachRun loadRun(const BuildArgs& a) {
  require(a.episode.empty() != a.images.empty(), "give exactly one of --episode DIR or --images DIR");
  if (!a.episode.empty()) {
    require(a.depth.empty() && a.camera.empty() && !a.hfov_deg,
            "--depth, --camera and --hfov go with --images (an episode folder names its camera)");
    return loadEpisodeTeachRun(a.episode);
  }
  require(a.camera.empty() || !a.hfov_deg, "give --camera fx,fy,cx,cy or --hfov DEG, not both");
  topomap::ImageFolderCamera camera;
  camera.hfov_deg = a.hfov_deg;
  if (!a.camera.empty()) camera.fx = a.camera[0], camera.fy = a.camera[1], camera.cx = a.camera[2], camera.cy = a.camera[3];
  return topomap::loadImageFolder(a.images, a.depth, camera);
}

void runBuild(const BuildArgs& a) {
  requireReplaceable(a.out, topomap::kMapMagic);  // before the work, not after it
  const topomap::TeachRun run = loadRun(a);
  // Simulator episodes default to gt perception, one's own images to the weight-free back-ends.
  topomap::MapSettings settings =
      topomap::loadMapSettings(a.perception ? parseEnum<perception::Backend>(*a.perception)
                               : a.images.empty() ? perception::Backend::kGt
                                                  : perception::Backend::kClassical,
                               a.config_file, a.overrides);
  if (a.window) settings.map.window = *a.window;
  settings.validate();
  ProgressBar bar(2 * run.frames.size(), "map build", !a.quiet);
  std::size_t reported = 0;
  const topomap::TopoMap map =
      topomap::buildMapForTeachRun(run, settings.perception, settings.map,
                                   [&](std::size_t done, std::size_t) { bar.tick(done - reported), reported = done; });
  bar.finish();
  topomap::saveMap(map, a.out);
  spdlog::info("map '{}': {} images ({}x{}), {} nodes, {} edges, goal node {}", a.out, map.imageCount(),
               map.meta.camera.width, map.meta.camera.height, map.graph.nodeCount(), map.graph.edges().size(),
               map.meta.goal_node ? std::to_string(*map.meta.goal_node) : std::string("unknown"));
}

void runShow(const ShowArgs& a) {
  const topomap::TopoMap map = topomap::loadMap(a.map);
  cv::Mat bgr;
  cv::cvtColor(topomap::drawMap(map, a.config), bgr, cv::COLOR_RGB2BGR);
  writeImageAtomic(a.out, bgr);
  spdlog::info("wrote '{}'", a.out);
}

CommandRegistrar reg("map", [](CLI::App& app) {
  auto* group = app.add_subcommand("map", "build and inspect topological maps");
  group->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  auto* b = group->add_subcommand("build", "build the object-level map of a teach run");
  b->add_option("--episode", build->episode, "episode folder (images/, instances/, episode.json)");
  b->add_option("--images", build->images,
                "folder of one's own PNG / JPG frames, any size, in natural order (frame_9 before frame_10)");
  b->add_option("--depth", build->depth, "with --images: depth files of the same names (.npy, 16-bit .png mm, .tif)");
  b->add_option("--camera", build->camera, "with --images: intrinsics fx,fy,cx,cy in pixels")
      ->delimiter(',')
      ->expected(4);
  b->add_option("--hfov", build->hfov_deg,
                withDefault("with --images: horizontal field of view, degrees", CameraConfig{}.hfov_deg));
  b->add_option("--out", build->out, "map folder to write")->required();
  b->add_option("--perception", build->perception,
                fmt::format("{} (default {} for --episode, {} for --images)",
                            withChoices<perception::Backend>("perception preset"), enumName(perception::Backend::kGt),
                            enumName(perception::Backend::kClassical)))
      ->check(enumCheck<perception::Backend>());
  b->add_option("--config", build->config_file, "YAML with perception: and map: settings");
  b->add_option("--set", build->overrides, "override a setting: key=value (e.g. map.window=4)");
  b->add_option("--window", build->window, "match each image with the next N images");
  b->add_flag("--quiet", build->quiet, "no progress bar");
  b->callback([build] { runBuild(*build); });

  auto show = std::make_shared<ShowArgs>();
  auto* s = group->add_subcommand("show", "draw a map's graph over its teach images into a PNG");
  s->add_option("map", show->map, "map folder")->required();
  s->add_option("--out", show->out, "PNG to write")->required();
  s->add_option("--columns", show->config.columns, "tiles per row");
  s->add_option("--scale", show->config.scale, "tile scale");
  s->add_option("--first", show->config.first_image, "first image drawn");
  s->add_option("--max-images", show->config.max_images, "images drawn at most");
  s->callback([show] { runShow(*show); });
});

}  // namespace
}  // namespace tango::app
