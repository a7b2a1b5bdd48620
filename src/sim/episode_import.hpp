#pragma once
// Datasets (dataset.hpp layout) from other tools' episodes, for `tango dataset
// import-reference`: the TANGO reference implementation's hm3d_iin_val.zip
// (reference_episodes.hpp) and habitat-lab's *.json.gz (habitat_episodes.hpp), in scenes
// found on disk (scene_files.hpp, matched by scene name). Habitat is never needed.
//
// Reference episodes keep their teach poses exactly (positions as stored, yaw of each
// rotation); the goal instance and category come from the folder name; the per-pose
// geodesics to the goal (the last pose) are measured on tango's navmesh of the scene, goal
// to pose as the reference does, and the starts follow its rule (docs/reference.md §3.5, assignStarts).
// Habitat episodes get a teach run: the agent's start pose, in-place turns onto its
// shortest navmesh path to the nearest goal point (a goal's view points, else its
// position), that path discretised as generated teach runs are (discretiseTeachPath),
// ending facing the goal object. The goal instance is the goal's object_id when the scene
// has it, else the non-structural instance covering most of the last teach image.
//
// Teach images, alt goals and fingerprints are made as for generated episodes. An episode
// whose scene was not found, whose goal instance is not in its scene or whose poses are
// not connected to its goal on the navmesh is skipped with its reason (dataset.json
// skipped_episodes; missing scenes also in skipped_scenes, listing their episodes).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/dataset_maker.hpp"
#include "sim/episode_generator.hpp"
#include "sim/habitat_episodes.hpp"
#include "sim/reference_episodes.hpp"
#include "sim/scene_files.hpp"

namespace tango::sim {

// One episode to import: its name, its scene's name, and how to make it in the loaded
// scene (tango::Error if it cannot be made there: the episode is skipped with that reason).
struct ImportItem {
  std::string name;
  std::string scene;
  std::function<Episode(const EpisodeSceneContext& context)> make;
};

// Tango episodes from the files' episodes (reference: id = folder name without its trailing '_').
Episode referenceEpisodeIn(const ReferenceEpisode& reference, const EpisodeSceneContext& context,
                           const EpisodeConfig& config);
Episode habitatEpisodeIn(const HabitatEpisode& habitat, const EpisodeSceneContext& context,
                         const EpisodeConfig& config);

// Writes the dataset of the items that could be made to `out` atomically (dataset.json
// kind = `kind`, source = `source`). Scenes load in parallel, each once. tango::Error if
// the config is invalid or no item could be made (the message gives the first reasons).
DatasetIndex importEpisodes(const std::filesystem::path& out, const std::string& kind, const std::string& source,
                            const std::vector<ImportItem>& items, const std::vector<SceneFiles>& scenes,
                            const std::filesystem::path& scenes_root, const DatasetConfig& config,
                            const DatasetProgress& progress = {});

// The reference archive (.zip: kind "reference") or a habitat-lab episode file (.json.gz
// or .json: kind "habitat") as import items; tango::Error as their readers.
struct ImportSource {
  std::string kind;
  std::vector<ImportItem> items;
};
ImportSource importSourceFromFile(const std::filesystem::path& episodes_file, const EpisodeConfig& config);

}  // namespace tango::sim
