#pragma once
// The scene options `tango dataset make` and `tango eval` share: datasets from mesh files
// and HM3D scenes instead of procedural houses.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "sim/dataset_maker.hpp"

namespace tango::app {

struct SceneOptions {
  std::vector<std::string> scenes;        // mesh files or folders (HM3D layouts included)
  std::string scenes_root;                // "" = the scene files' common parent
  std::optional<int> episodes_per_scene;  // overrides the config's episodes_per_house

  // Adds --scenes, --scenes-root and --episodes-per-scene to `command`.
  void add(CLI::App* command);
  bool given() const { return !scenes.empty(); }
};

// Makes a dataset at `out` from the scenes (at most `max_scenes` of them, in name order,
// when given) with a progress bar; prints one summary line. tango::Error as
// sim::makeSceneDataset.
sim::DatasetIndex makeDatasetFromScenes(const SceneOptions& options, sim::DatasetConfig config, const std::string& out,
                                        bool quiet, std::optional<int> max_scenes = std::nullopt);

// A dataset made earlier from scenes (eval --generate resuming into OUT/dataset) must have
// been made from the same scenes (by name; hosted or skipped) as these options find.
// tango::Error naming both lists otherwise.
void requireDatasetFromScenes(const std::string& dataset, const SceneOptions& options,
                              std::optional<int> max_scenes = std::nullopt);

}  // namespace tango::app
