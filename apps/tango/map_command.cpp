// `tango map build` and `tango map show`: thin over topomap/.
#include <spdlog/spdlog.h>

#include <opencv2/imgproc.hpp>

#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/output_dir.hpp"
#include "core/progress.hpp"
#include "topomap/map_drawing.hpp"
#include "topomap/map_io.hpp"
#include "topomap/teach_run.hpp"

namespace tango::app {
namespace {

struct BuildArgs {
  std::string episode, out, perception = "gt";
  topomap::MapBuildConfig config;
  bool quiet = false;
};

struct ShowArgs {
  std::string map, out;
  topomap::MapDrawConfig config;
};

void runBuild(const BuildArgs& a) {
  requireReplaceable(a.out, topomap::kMapMagic);  // before the work, not after it
  const topomap::TeachRun run = topomap::loadTeachRun(a.episode);
  ProgressBar bar(2 * run.frames.size(), "map build", !a.quiet);
  std::size_t reported = 0;
  const topomap::TopoMap map =
      topomap::buildMapForTeachRun(run, perception::perceptionPreset(a.perception), a.config,
                                   [&](std::size_t done, std::size_t) { bar.tick(done - reported), reported = done; });
  bar.finish();
  topomap::saveMap(map, a.out);
  spdlog::info("map '{}': {} images, {} nodes, {} edges, goal node {}", a.out, map.imageCount(),
               map.graph.nodeCount(), map.graph.edges().size(),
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
  b->add_option("--episode", build->episode, "episode folder (images/, instances/, episode.json)")->required();
  b->add_option("--out", build->out, "map folder to write")->required();
  b->add_option("--perception", build->perception, "perception preset: gt | classical | dnn")
      ->check(CLI::IsMember({"gt", "classical", "dnn"}));
  b->add_option("--window", build->config.window, "match each image with the next N images");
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
