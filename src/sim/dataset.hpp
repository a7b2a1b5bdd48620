#pragma once
// The on-disk episode dataset (docs/dataset_format.md describes every key). One folder
// per episode:
//   DIR/episode.json          {"format": "tango-episode", "version": 3, ...} (keys below)
//   DIR/images/00000.png      teach RGB, 8-bit, one per teach pose (5-digit index)
//   DIR/depth/00000.png       teach depth, 16-bit, millimetres (0 = no hit)
//   DIR/instances/00000.png   teach instance ids, 16-bit (0 = none)
// episode.json keys: id, scene {kind "house"|"mesh"|"hm3d", house_seed, house {...},
// mesh_path, semantic_mesh_path, semantic_table_path, mesh_import {...}, fingerprint
// (Scene::fingerprint, 16 hex digits: loading the episode's scene checks it)},
// navmesh {...}, generator_seed, goal {instance_id, category, position [x,y,z],
// object_center [x,y,z]}, teach {camera {...CameraConfig}, poses [{position, yaw_rad}],
// geodesic_to_goal_m [...]}, robot_camera {...}, starts {easy|hard|full: {index, geodesic_m}},
// success {distance_m, max_steps}, alt_goal (null or {instance_id, category, image_index,
// position, score}). Versions 2 (no kind "hm3d", no semantic paths) still load.
// A dataset is a folder of episode folders plus DATASET/dataset.json (DatasetIndex:
// {"format": "tango-dataset", "version": 2, kind, source, seed, episodes_per_scene,
// houses, house_seeds, skipped_house_seeds, scenes_root, scenes, skipped_scenes,
// skipped_episodes, episodes [ids], config}); version 1 (houses only) still loads.
// Mesh and HM3D episodes store scene paths relative to the dataset's scenes root, so a
// dataset and its scenes can move: datasetScenesRoot finds them.
// Every write is atomic; every load validates and throws tango::Error naming the file.
#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <vector>

#include "core/observation.hpp"
#include "sim/episode.hpp"

namespace tango::sim {

inline constexpr int kEpisodeFormatVersion = 3;  // 2: scene.fingerprint; 3: HM3D scenes
inline constexpr int kDatasetFormatVersion = 2;  // 2: mesh/HM3D scenes, imports, scenes_root

// Depth as stored: metres rounded to whole millimetres (0 stays 0, beyond 65.535 m clamps).
// The generator stores depth already quantised, so a saved episode loads back bit-exactly.
cv::Mat quantizeDepth(const cv::Mat& depth_m);

// Writes DIR atomically (replacing an existing DIR). `frames` holds one observation per
// teach pose (rgb CV_8UC3 RGB, depth CV_32FC1 m, instances CV_32SC1 ids < 65536) of the
// teach camera's size. tango::Error on inconsistent input.
void saveEpisode(const std::filesystem::path& dir, const Episode& episode, const std::vector<Observation>& frames);

// episode.json only, validated (format, version, types, finite numbers, Episode::validate).
Episode loadEpisode(const std::filesystem::path& dir);
// The teach images of a loaded episode: as many of each kind as poses, teach-camera sized.
std::vector<Observation> loadTeachImages(const std::filesystem::path& dir, const Episode& episode);

struct EpisodeFolder {
  Episode episode;
  std::vector<Observation> frames;
};
EpisodeFolder loadEpisodeFolder(const std::filesystem::path& dir);

// Episode <-> JSON (the episode.json document); `origin` names the file in errors.
nlohmann::json episodeToJson(const Episode& episode);
Episode episodeFromJson(const nlohmann::json& json, const std::string& origin);

// DATASET/dataset.json.
struct DatasetScene {
  std::string name;                // scene name (HM3D id, mesh file stem)
  std::uint64_t fingerprint = 0;   // Scene::fingerprint of the scene the episodes were made in
  int episodes = 0;                // episodes made in it
};
struct DatasetSkip {
  std::string name;    // scene or episode name
  std::string reason;  // why it was skipped (a tango::Error message)
};
struct DatasetIndex {
  std::string kind = "houses";  // houses | scenes | reference | habitat (what made the dataset)
  std::string source;           // imports: the episode file's name; "" otherwise
  std::uint64_t seed = 0;
  int episodes_per_scene = 0;   // per house or scene; 0 for imports (as many as the file holds)
  int houses = 0;
  std::vector<std::uint64_t> house_seeds;          // accepted houses, in order
  std::vector<std::uint64_t> skipped_house_seeds;  // houses that could not host the episodes
  std::string scenes_root;                         // relative to the dataset folder, or absolute
  std::vector<DatasetScene> scenes;                // mesh / HM3D scenes with episodes, in order
  std::vector<DatasetSkip> skipped_scenes;         // scenes that could not host the episodes
  std::vector<DatasetSkip> skipped_episodes;       // imports: episodes that could not be made
  std::vector<std::string> episodes;               // episode folder names, sorted
  std::string config_json;                         // the generator config (JSON text)
};
void saveDatasetIndex(const std::filesystem::path& dataset_dir, const DatasetIndex& index);
// Validated: every listed episode folder must exist (its contents are checked by loadEpisode).
DatasetIndex loadDatasetIndex(const std::filesystem::path& dataset_dir);

// Where a dataset's scene paths are relative to: `override` if given (tango eval
// --scenes-root), else the index's scenes_root (relative to dataset_dir), else "" (paths
// stay as they are: house datasets, hand-made ones with absolute paths).
std::filesystem::path datasetScenesRoot(const std::filesystem::path& dataset_dir, const DatasetIndex& index,
                                        const std::filesystem::path& override_root = {});

// loadEpisode(dataset_dir / name) with its scene paths resolved against scenes_root.
Episode loadDatasetEpisode(const std::filesystem::path& dataset_dir, const std::string& name,
                           const std::filesystem::path& scenes_root);
// loadEpisode(episode_dir), its scene paths resolved against the scenes root of the
// dataset holding it (the parent folder's dataset.json), if it is in one.
Episode loadEpisodeInDataset(const std::filesystem::path& episode_dir);

}  // namespace tango::sim
