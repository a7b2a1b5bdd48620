#include "dataset_import_command.hpp"

#include <tbb/global_control.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "sim/episode_import.hpp"

namespace tango::app {
namespace {

struct ImportOptions {
  std::string episodes, out, scenes_root, config_file;
  std::vector<std::string> scenes, overrides;
  int threads = 0;
  bool quiet = false;
};

void runImport(const ImportOptions& o) {
  sim::DatasetConfig config;
  if (!o.config_file.empty()) loadYamlFile(config, o.config_file);
  applyOverrides(config, o.overrides);
  config.validate();
  sim::checkDatasetOutput(o.out);
  require(o.threads >= 0, "--threads = {}: expected >= 0 (0 = all cores)", o.threads);
  std::optional<tbb::global_control> limit;
  if (o.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, o.threads);
  const sim::ImportSource source = sim::importSourceFromFile(o.episodes, config.episode);
  const std::vector<sim::SceneFiles> scenes =
      sim::findScenes(std::vector<std::filesystem::path>(o.scenes.begin(), o.scenes.end()));
  const std::filesystem::path root =
      o.scenes_root.empty() ? sim::commonSceneRoot(scenes) : std::filesystem::path(o.scenes_root);
  ProgressBar bar(source.items.size(), "import", !o.quiet);
  const sim::DatasetIndex index = sim::importEpisodes(o.out, source.kind, std::filesystem::path(o.episodes).filename().string(),
                                                      source.items, scenes, root, config, [&] { bar.tick(); });
  bar.finish();
  std::printf("imported %zu of %zu episodes (%zu scenes) from %s to %s\n", index.episodes.size(), source.items.size(),
              index.scenes.size(), o.episodes.c_str(), o.out.c_str());
  for (const auto& s : index.skipped_scenes) std::printf("  skipped scene %s: %s\n", s.name.c_str(), s.reason.c_str());
  for (const auto& s : index.skipped_episodes)
    std::printf("  skipped episode %s: %s\n", s.name.c_str(), s.reason.c_str());
}

}  // namespace

void addImportReferenceCommand(CLI::App* group) {
  auto o = std::make_shared<ImportOptions>();
  auto* cmd = group->add_subcommand(
      "import-reference", "episodes of the TANGO reference (hm3d_iin_val.zip) or habitat-lab (*.json.gz) in real scenes");
  cmd->add_option("--episodes", o->episodes, "hm3d_iin_val.zip, or a habitat-lab episode file (.json.gz / .json)")
      ->required();
  cmd->add_option("--scenes", o->scenes, "folders (or files) holding the scenes, e.g. HM3D's val/ folder")->required();
  cmd->add_option("--scenes-root", o->scenes_root, "folder scene paths are stored relative to (default: common parent)");
  cmd->add_option("--out", o->out, "output folder (new, empty, or an earlier dataset)")->required();
  cmd->add_option("--config", o->config_file, "YAML file with dataset settings (navmesh, render, episode, mesh_import)");
  cmd->add_option("--set", o->overrides, "override a setting: key=value (e.g. navmesh.agent_radius_m=0.18)");
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
  cmd->callback([o] { runImport(*o); });
}

}  // namespace tango::app
