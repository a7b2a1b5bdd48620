// `tango dataset make|check|import-reference`: build the benchmark episode dataset (from
// procedural houses, or from mesh / HM3D scenes), validate one, or import other tools'
// episodes (dataset_import_command.cpp).
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "dataset_import_command.hpp"
#include "scene_dataset_options.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "sim/dataset.hpp"
#include "sim/dataset_maker.hpp"
#include "sim/episode_generator.hpp"

namespace tango::app {
namespace {

struct MakeOptions {
  std::string out;
  std::string config_file;
  std::vector<std::string> overrides;
  std::optional<int> houses, episodes_per_house;
  std::optional<std::uint64_t> seed;
  SceneOptions scenes;
  int threads = 0;
  bool quiet = false;
};

void runMake(const MakeOptions& o) {
  sim::DatasetConfig config;
  if (!o.config_file.empty()) loadYamlFile(config, o.config_file);
  applyOverrides(config, o.overrides);
  if (o.houses) config.houses = *o.houses;
  if (o.episodes_per_house) config.episodes_per_house = *o.episodes_per_house;
  if (o.seed) config.seed = *o.seed;
  config.validate();
  sim::checkDatasetOutput(o.out);
  require(o.threads >= 0, "--threads = {}: expected >= 0 (0 = all cores)", o.threads);
  std::optional<tbb::global_control> limit;
  if (o.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
  if (o.scenes.given()) {
    require(!o.houses, "--houses is for procedural houses: give it or --scenes, not both");
    makeDatasetFromScenes(o.scenes, config, o.out, o.quiet);
    return;
  }
  require(!o.scenes.episodes_per_scene && o.scenes.scenes_root.empty(),
          "--episodes-per-scene and --scenes-root need --scenes (houses: --episodes-per-house)");
  ProgressBar bar(static_cast<std::size_t>(config.houses) * config.episodes_per_house, "dataset", !o.quiet);
  const sim::DatasetIndex index = sim::makeDataset(o.out, config, [&] { bar.tick(); });
  bar.finish();
  std::printf("wrote %zu episodes from %zu houses (%zu house seeds skipped) to %s\n", index.episodes.size(),
              index.house_seeds.size(), index.skipped_house_seeds.size(), o.out.c_str());
}

void runCheck(const std::string& dir, bool scenes, const std::string& scenes_root) {
  const sim::DatasetIndex index = sim::loadDatasetIndex(dir);
  const std::filesystem::path root = sim::datasetScenesRoot(dir, index, scenes_root);
  std::size_t frames = 0;
  for (const auto& name : index.episodes) {
    const sim::EpisodeFolder folder = sim::loadEpisodeFolder(std::filesystem::path(dir) / name);
    frames += folder.frames.size();
    if (scenes) {
      const sim::Scene scene = sim::loadScene(folder.episode.scene.resolvedAgainst(root));
      sim::checkEpisodeInScene(folder.episode, sim::NavMesh::build(scene, folder.episode.navmesh));
    }
  }
  std::printf("%s: %zu episodes, %zu teach images, all valid%s\n", dir.c_str(), index.episodes.size(), frames,
              scenes ? " (poses on their scenes' navmeshes)" : "");
}

const CommandRegistrar kRegistrar("dataset", [](CLI::App& app) {
  auto* group = app.add_subcommand("dataset", "episode datasets (teach runs, start poses, goals)");
  group->require_subcommand(1);

  auto make_opts = std::make_shared<MakeOptions>();
  auto* make = group->add_subcommand("make", "generate episodes and teach images in houses or in mesh/HM3D scenes");
  make->add_option("--out", make_opts->out, "output folder (new, empty, or an earlier dataset)")->required();
  make->add_option("--houses", make_opts->houses, withDefault("houses", sim::DatasetConfig{}.houses));
  make->add_option("--episodes-per-house", make_opts->episodes_per_house,
                   withDefault("episodes per house", sim::DatasetConfig{}.episodes_per_house));
  make->add_option("--seed", make_opts->seed, withDefault("dataset seed", sim::DatasetConfig{}.seed));
  make_opts->scenes.add(make);
  make->add_option("--config", make_opts->config_file, "YAML file with dataset settings");
  make->add_option("--set", make_opts->overrides, "override a setting: key=value (e.g. episode.max_poses=120)");
  make->add_option("--threads", make_opts->threads, "worker threads (0 = all cores)");
  make->add_flag("-q,--quiet", make_opts->quiet, "no progress bar");
  make->callback([make_opts] { runMake(*make_opts); });

  auto check_dir = std::make_shared<std::string>();
  auto check_root = std::make_shared<std::string>();
  auto check_scenes = std::make_shared<bool>(false);
  auto* check = group->add_subcommand("check", "load and validate every episode of a dataset");
  check->add_option("dir", *check_dir, "dataset folder")->required();
  check->add_flag("--scenes", *check_scenes, "also rebuild each scene and check the poses lie on its navmesh");
  check->add_option("--scenes-root", *check_root, "where the dataset's mesh scenes are (default: as dataset.json says)");
  check->callback([check_dir, check_scenes, check_root] { runCheck(*check_dir, *check_scenes, *check_root); });

  addImportReferenceCommand(group);
});

}  // namespace
}  // namespace tango::app
