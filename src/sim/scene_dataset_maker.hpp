#pragma once
// Building a dataset (dataset.hpp layout) from mesh files and HM3D scenes found on disk
// (scene_files.hpp), for `tango dataset make --scenes`.
//
// Scene k (in name order) hosts config.episodes_per_house episodes generated with seed
// deriveSeed(config.seed, k), named "<scene name>_ep<jj>_<category>_<instance>". A scene
// that fails to load (a corrupt or Basis-textured file, a bad semantic table) or cannot
// host its episodes (no goal object, no start 8-10 m away) is skipped: logged and listed
// in dataset.json skipped_scenes with the reason. Every episode stores its scene's paths
// relative to `scenes_root` and the scene's fingerprint; dataset.json stores scenes_root
// relative to the dataset folder (absolute when they share no folder), so the dataset and
// its scenes can move together, or apart with `tango eval --scenes-root`.
#include <filesystem>
#include <vector>

#include "sim/dataset_maker.hpp"
#include "sim/scene_files.hpp"

namespace tango::sim {

// The scenes root as dataset.json stores it: `scenes_root` relative to `dataset_dir`.
std::string storedScenesRoot(const std::filesystem::path& dataset_dir, const std::filesystem::path& scenes_root);

// Writes the dataset to `out` atomically (as makeDataset). tango::Error if the config is
// invalid, a scene file lies outside `scenes_root`, or no scene could host its episodes
// (the message lists each scene's reason).
DatasetIndex makeSceneDataset(const std::filesystem::path& out, const std::vector<SceneFiles>& scenes,
                              const std::filesystem::path& scenes_root, const DatasetConfig& config,
                              const DatasetProgress& progress = {});

}  // namespace tango::sim
