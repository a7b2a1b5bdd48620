#include "scene_dataset_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <set>

#include "core/error.hpp"
#include "help_text.hpp"
#include "core/progress.hpp"
#include "sim/scene_dataset_maker.hpp"

namespace tango::app {

void SceneOptions::add(CLI::App* command) {
  command->add_option("--scenes", scenes,
                      "mesh files or folders (glb/gltf/obj/ply/dae; HM3D <id>.glb + <id>.semantic.glb/.txt)");
  command->add_option("--scenes-root", scenes_root,
                      "folder the scene paths are stored relative to (default: the scenes' common parent)");
  command->add_option("--episodes-per-scene", episodes_per_scene,
                      withDefault("episodes per scene", sim::DatasetConfig{}.episodes_per_house));
}

namespace {

// The scenes the options name, at most `max_scenes` of them in name order.
std::vector<sim::SceneFiles> selectedScenes(const SceneOptions& o, std::optional<int> max_scenes) {
  std::vector<std::filesystem::path> paths(o.scenes.begin(), o.scenes.end());
  std::vector<sim::SceneFiles> scenes = sim::findScenes(paths);
  if (max_scenes) {
    require(*max_scenes >= 1, "--generate {} with --scenes: expected at least one scene", *max_scenes);
    if (static_cast<int>(scenes.size()) > *max_scenes) scenes.resize(static_cast<std::size_t>(*max_scenes));
  }
  return scenes;
}

}  // namespace

void requireDatasetFromScenes(const std::string& dataset, const SceneOptions& o, std::optional<int> max_scenes) {
  std::set<std::string> wanted, made;
  for (const auto& s : selectedScenes(o, max_scenes)) wanted.insert(s.name);
  const sim::DatasetIndex index = sim::loadDatasetIndex(dataset);
  for (const auto& s : index.scenes) made.insert(s.name);
  for (const auto& s : index.skipped_scenes) made.insert(s.name);
  require(wanted == made, "dataset '{}' was made from other scenes ({}): expected {}; use another output folder or "
          "remove it", dataset, fmt::join(made, ", "), fmt::join(wanted, ", "));
}

sim::DatasetIndex makeDatasetFromScenes(const SceneOptions& o, sim::DatasetConfig config, const std::string& out,
                                        bool quiet, std::optional<int> max_scenes) {
  std::vector<sim::SceneFiles> scenes = selectedScenes(o, max_scenes);
  if (o.episodes_per_scene) config.episodes_per_house = *o.episodes_per_scene;
  config.validate();
  const std::filesystem::path root =
      o.scenes_root.empty() ? sim::commonSceneRoot(scenes) : std::filesystem::path(o.scenes_root);
  ProgressBar bar(scenes.size() * static_cast<std::size_t>(config.episodes_per_house), "dataset", !quiet);
  const sim::DatasetIndex index = sim::makeSceneDataset(out, scenes, root, config, [&] { bar.tick(); });
  bar.finish();
  std::printf("wrote %zu episodes from %zu scenes (%zu skipped) to %s\n", index.episodes.size(), index.scenes.size(),
              index.skipped_scenes.size(), out.c_str());
  for (const auto& s : index.skipped_scenes) std::printf("  skipped scene %s: %s\n", s.name.c_str(), s.reason.c_str());
  return index;
}

}  // namespace tango::app
