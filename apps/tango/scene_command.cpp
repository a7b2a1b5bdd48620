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
#include "sim/episode.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"
#include "sim/top_down_map.hpp"

namespace tango::app {
namespace {

struct ShowOptions {
  std::optional<std::uint64_t> house;
  std::string mesh;
  std::string episode_dir;
  std::string out;
  std::string config_file;             // YAML with house:, mesh_import:, navmesh:, render:, top_down: keys
  std::vector<std::string> overrides;  // house.*, mesh_import.*, navmesh.*, top_down.* settings
};

// House and picture settings that --set can reach.
struct ShowConfig {
  sim::HouseConfig house;
  sim::MeshImportOptions mesh_import;
  sim::NavMeshConfig navmesh;
  sim::RenderConfig render;
  sim::TopDownOptions top_down;
  void validate(const ConfigKey& key = {}) const {
    house.validate(key / "house");
    mesh_import.validate(key / "mesh_import");
    navmesh.validate(key / "navmesh");
    render.validate(key / "render");
    top_down.validate(key / "top_down");
  }
  template <class V>
  void visit(V&& v) {
    v("house", house, "procedural house generator");
    v("mesh_import", mesh_import, "mesh import");
    v("render", render, "renderer");
    v("navmesh", navmesh, "navigation mesh");
    v("top_down", top_down, "picture settings");
  }
};

void runShow(const ShowOptions& o) {
  const int sources = (o.house ? 1 : 0) + (o.mesh.empty() ? 0 : 1);
  require(sources <= 1, "scene show: expected one of --house SEED and --mesh FILE, not both");
  require(sources == 1 || !o.episode_dir.empty(), "scene show: expected --house SEED, --mesh FILE or --episode DIR");
  ShowConfig config;
  std::optional<sim::Episode> episode;
  sim::SceneRef ref;
  if (!o.episode_dir.empty()) {
    episode = sim::loadEpisodeInDataset(o.episode_dir);
    ref = episode->scene;
    config.house = ref.house;
    config.mesh_import = ref.mesh_import;
    config.navmesh = episode->navmesh;
  }
  if (o.house) {
    require(!episode || (ref.kind == sim::SceneRef::Kind::kHouse && ref.house_seed == *o.house),
            "scene show: --house {} but episode '{}' belongs to {}", *o.house, episode->id, ref.describe());
    ref.kind = sim::SceneRef::Kind::kHouse;
    ref.house_seed = *o.house;
  }
  if (!o.mesh.empty()) {
    ref.kind = sim::SceneRef::Kind::kMesh;
    ref.mesh_path = o.mesh;
  }
  if (!o.config_file.empty()) loadYamlFile(config, o.config_file);
  applyOverrides(config, o.overrides);
  ref.house = config.house;
  ref.mesh_import = config.mesh_import;
  const sim::Scene scene = sim::loadScene(ref);
  const sim::NavMesh navmesh = sim::NavMesh::build(scene, config.navmesh);
  const sim::Renderer renderer(scene, config.render);
  const cv::Mat rgb = sim::drawTopDownMap(scene, navmesh, renderer, episode ? &*episode : nullptr, config.top_down);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writeImageAtomic(o.out, bgr);
  std::printf("wrote %s (%dx%d, %s%s)\n", o.out.c_str(), rgb.cols, rgb.rows, ref.describe().c_str(),
              episode ? (", episode " + episode->id).c_str() : "");
}

const CommandRegistrar kRegistrar("scene", [](CLI::App& app) {
  auto* group = app.add_subcommand("scene", "inspect scenes");
  group->require_subcommand(1);
  auto o = std::make_shared<ShowOptions>();
  auto* show = group->add_subcommand("show", "top-down PNG: navigable area, instances, an episode's teach path");
  show->add_option("--house", o->house, "procedural house seed");
  show->add_option("--mesh", o->mesh, "mesh file (glb, gltf, obj, ply, dae)");
  show->add_option("--episode", o->episode_dir, "episode folder: draw its teach path (and use its house)");
  show->add_option("--out", o->out, "output PNG")->required();
  show->add_option("--config", o->config_file, "YAML file with house:, mesh_import:, navmesh:, render:, top_down: keys");
  show->add_option("--set", o->overrides, "override a setting: key=value (house.*, mesh_import.*, navmesh.*, render.*, top_down.*)");
  show->callback([o] { runShow(*o); });
});

}  // namespace
}  // namespace tango::app
