#pragma once
// Building the benchmark dataset (dataset.hpp layout): procedural houses, each hosting
// `episodes_per_house` episodes with rendered teach images and alt goals.
//
// House selection rule: candidate k = 0, 1, 2, ... has house seed deriveSeed(seed, k); a
// candidate whose house has no navigable area or cannot host all its episodes is skipped
// (logged, listed in dataset.json "skipped_house_seeds"); the dataset takes the first
// `houses` usable candidates in k order. Episode folders are named
// "house<kkkk>_ep<jj>_<category>_<instance>" by candidate index k, so a skipped candidate
// leaves a gap in the numbering. Candidates run in parallel (TBB) in batches of the number
// still needed, so the result does not depend on the thread count.
#include <filesystem>
#include <functional>

#include "core/config_key.hpp"
#include "sim/dataset.hpp"
#include "sim/episode.hpp"
#include "sim/house_generator.hpp"
#include "sim/navmesh.hpp"
#include "sim/renderer.hpp"

namespace tango::sim {

struct DatasetConfig {
  int houses = 36;                // houses in the dataset (paper: 36 HM3D val scenes)
  int episodes_per_house = 3;     // episodes per house or mesh scene (paper: 3)
  std::uint64_t seed = 0;         // dataset seed; house seeds derive from it
  int max_skipped_houses = 200;   // give up after this many unusable candidates
  HouseConfig house;
  MeshImportOptions mesh_import;  // mesh and HM3D scenes (scene_dataset_maker.hpp)
  NavMeshConfig navmesh;
  RenderConfig render;
  EpisodeConfig episode;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("houses", houses, "houses in the dataset");
    v("episodes_per_house", episodes_per_house, "episodes per house or mesh scene");
    v("seed", seed, "dataset seed (house seeds derive from it)");
    v("max_skipped_houses", max_skipped_houses, "unusable house candidates tolerated before giving up");
    v("house", house, "procedural house generator");
    v("mesh_import", mesh_import, "mesh and HM3D scene import (tango dataset make --scenes)");
    v("navmesh", navmesh, "navigation mesh");
    v("render", render, "renderer");
    v("episode", episode, "episode generator");
  }
};

// Progress callback: called once per saved episode (from worker threads).
using DatasetProgress = std::function<void()>;

// Writes the dataset to `out` atomically (built under a temporary name, then moved into place).
// `out` must not exist, be empty, or be an earlier dataset (it is replaced; its marker file
// says so, core/output_dir.hpp). tango::Error if the config is invalid or too many candidate
// houses are unusable.
DatasetIndex makeDataset(const std::filesystem::path& out, const DatasetConfig& config,
                         const DatasetProgress& progress = {});

// tango::Error unless `out` can take a dataset: absent, an empty folder, or a dataset folder.
void checkDatasetOutput(const std::filesystem::path& out);

// tango::Error unless the dataset in `dir` was made by the maker of `kind` ("houses",
// "scenes") with exactly `config` (houses, episodes per house or scene, seed and every
// generator setting), naming what differs: reusing a dataset made with other settings
// would evaluate other episodes than asked for. (Which scene files a "scenes" dataset
// was made from is not compared: their names are in its index.)
void requireDatasetMadeWith(const std::filesystem::path& dir, const DatasetConfig& config, const std::string& kind);

// All episodes of one house candidate, saved under `dir` (one folder each); returns their
// folder names. tango::Error if the house is unusable (nothing is left under `dir` then).
std::vector<std::string> makeHouseEpisodes(const std::filesystem::path& dir, std::uint64_t house_seed,
                                           const std::string& label, const DatasetConfig& config,
                                           const DatasetProgress& progress = {});

// `config.episodes_per_house` episodes in a loaded scene (`ref` names it and is stored in
// each), teach images and alt goals included, saved under `dir`; their folder names.
// tango::Error if the scene cannot host them (nothing is left under `dir` then).
std::vector<std::string> makeSceneEpisodes(const std::filesystem::path& dir, const Scene& scene, const SceneRef& ref,
                                           const std::string& label, std::uint64_t seed, const DatasetConfig& config,
                                           const DatasetProgress& progress = {});

}  // namespace tango::sim
