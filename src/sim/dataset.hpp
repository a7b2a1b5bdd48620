#pragma once
// The on-disk episode dataset. One folder per episode:
//   DIR/episode.json          {"format": "tango-episode", "version": 2, ...} (keys below)
//   DIR/images/00000.png      teach RGB, 8-bit, one per teach pose (5-digit index)
//   DIR/depth/00000.png       teach depth, 16-bit, millimetres (0 = no hit)
//   DIR/instances/00000.png   teach instance ids, 16-bit (0 = none)
// episode.json keys: id, scene {kind "house"|"mesh", house_seed, house {...}, mesh_path,
// mesh_import {...}, fingerprint (Scene::fingerprint, 16 hex digits: loading the episode's
// scene checks it)},
// navmesh {...}, generator_seed, goal {instance_id, category, position [x,y,z],
// object_center [x,y,z]}, teach {camera {...CameraConfig}, poses [{position, yaw_rad}],
// geodesic_to_goal_m [...]}, robot_camera {...}, starts {easy|hard|full: {index, geodesic_m}},
// success {distance_m, max_steps}, alt_goal (null or {instance_id, category, image_index,
// position, score}).
// A dataset is a folder of episode folders plus DATASET/dataset.json
// ({"format": "tango-dataset", "version": 1, seed, houses, episodes_per_house, config,
// house_seeds, skipped_house_seeds, episodes [ids]}).
// Every write is atomic; every load validates and throws tango::Error naming the file.
#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <vector>

#include "core/observation.hpp"
#include "sim/episode.hpp"

namespace tango::sim {

inline constexpr int kEpisodeFormatVersion = 2;  // 2: scene.fingerprint
inline constexpr int kDatasetFormatVersion = 1;
// Marker kinds of the folders (core/output_dir.hpp): an episode folder, a dataset folder.
inline constexpr const char* kEpisodeKind = "tango-episode";
inline constexpr const char* kDatasetKind = "tango-dataset";

// Depth as stored: metres rounded to whole millimetres (0 stays 0, beyond 65.535 m clamps).
// The generator stores depth already quantised, so a saved episode loads back bit-exactly.
cv::Mat quantizeDepth(const cv::Mat& depth_m);

// Writes DIR atomically (replacing an existing episode folder; anything else there is an error). `frames` holds one observation per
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
struct DatasetIndex {
  std::uint64_t seed = 0;
  int houses = 0;
  int episodes_per_house = 0;
  std::vector<std::uint64_t> house_seeds;          // accepted houses, in order
  std::vector<std::uint64_t> skipped_house_seeds;  // houses that could not host the episodes
  std::vector<std::string> episodes;               // episode folder names, sorted
  std::string config_json;                         // the generator config (JSON text)
};
void saveDatasetIndex(const std::filesystem::path& dataset_dir, const DatasetIndex& index);
// Validated: every listed episode folder must exist (its contents are checked by loadEpisode).
DatasetIndex loadDatasetIndex(const std::filesystem::path& dataset_dir);

}  // namespace tango::sim
