// `tango scene show`: a top-down PNG of a house with navigability, instances and
// optionally an episode's teach path.
#include <memory>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "sim/dataset.hpp"
#include "sim/house_generator.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/top_down_map.hpp"

namespace tango::app {
namespace {

struct ShowOptions {
  std::optional<std::uint64_t> house;
  std::string episode_dir;
  std::string out;
  std::vector<std::string> overrides;  // house.* / top_down.* settings
};

// House and picture settings that --set can reach.
struct ShowConfig {
  sim::HouseConfig house;
  sim::NavMeshConfig navmesh;
  sim::TopDownOptions top_down;
  void validate() const {
    house.validate();
    navmesh.validate();
    top_down.validate();
  }
  template <class V>
  void visit(V&& v) {
    v("house", house, "procedural house generator");
    v("navmesh", navmesh, "navigation mesh");
    v("top_down", top_down, "picture settings");
  }
};

void runShow(const ShowOptions& o) {
  require(o.house || !o.episode_dir.empty(), "scene show: expected --house SEED or --episode DIR");
  require(!o.out.empty(), "scene show: expected --out FILE.png");
  ShowConfig config;
  std::optional<sim::Episode> episode;
  std::uint64_t seed = o.house.value_or(0);
  if (!o.episode_dir.empty()) {
    episode = sim::loadEpisode(o.episode_dir);
    require(episode->scene.kind == sim::SceneRef::Kind::kHouse,
            "scene show: episode '{}' uses {}: only procedural houses can be shown by this build", episode->id,
            episode->scene.describe());
    require(!o.house || *o.house == episode->scene.house_seed,
            "scene show: --house {} but episode '{}' belongs to house seed {}", seed, episode->id,
            episode->scene.house_seed);
    seed = episode->scene.house_seed;
    config.house = episode->scene.house;
    config.navmesh = episode->navmesh;
  }
  applyOverrides(config, o.overrides);
  const sim::Scene scene = sim::generateHouse(seed, config.house);
  const sim::NavMesh navmesh = sim::NavMesh::build(scene, config.navmesh);
  const sim::Renderer renderer(scene);
  const cv::Mat rgb = sim::drawTopDownMap(scene, navmesh, renderer, episode ? &*episode : nullptr, config.top_down);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writeImageAtomic(o.out, bgr);
  std::printf("wrote %s (%dx%d, house seed %llu%s)\n", o.out.c_str(), rgb.cols, rgb.rows,
              static_cast<unsigned long long>(seed), episode ? (", episode " + episode->id).c_str() : "");
}

const CommandRegistrar kRegistrar("scene", [](CLI::App& app) {
  auto* group = app.add_subcommand("scene", "inspect scenes");
  group->require_subcommand(1);
  auto o = std::make_shared<ShowOptions>();
  auto* show = group->add_subcommand("show", "top-down PNG: navigable area, instances, an episode's teach path");
  show->add_option("--house", o->house, "procedural house seed");
  show->add_option("--episode", o->episode_dir, "episode folder: draw its teach path (and use its house)");
  show->add_option("--out", o->out, "output PNG")->required();
  show->add_option("--set", o->overrides, "override a setting: key=value (house.*, navmesh.*, top_down.*)");
  show->callback([o] { runShow(*o); });
});

}  // namespace
}  // namespace tango::app
