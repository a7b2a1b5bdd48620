#pragma once
// Reading a teach run (an episode folder) for map building. The only place that knows
// the episode layout, so it adapts in one function. Fields read:
//   DIR/images/NNNNN.png     teach RGB (8-bit, 3 or 4 channels), NNNNN = 00000, 00001, ...
//                            (consecutive from 0; the first missing number ends the run)
//   DIR/instances/NNNNN.png  16-bit instance ids per pixel (optional; needed by gt perception)
//   DIR/depth/NNNNN.npy      float32 planar depth in metres (optional)
// A benchmark episode folder (episode.json with "format": "tango-episode") is the
// simulator's (eval::loadTeachFolder reads both kinds); here it is a tango::Error. Otherwise:
//   DIR/episode.json         optional object with
//                              "camera": { CameraConfig keys }  (defaults where absent)
//                              "goal_instance_id": integer     (the goal object)
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/observation.hpp"
#include "perception/perception_config.hpp"
#include "topomap/map_builder.hpp"

namespace tango::topomap {

struct TeachRun {
  std::vector<Observation> frames;
  CameraConfig camera;
  std::optional<std::uint32_t> goal_instance_id;
  std::string source;  // the folder it came from
};

// tango::Error naming the file on a missing folder, no images, undecodable or
// mismatched images, a malformed episode.json or a benchmark episode folder.
TeachRun loadTeachRun(const std::filesystem::path& dir);
// Whether DIR/episode.json declares a benchmark episode ("format": "tango-episode").
bool isBenchmarkEpisodeFolder(const std::filesystem::path& dir);
// Writes the layout above (tests and tools that generate episodes).
void saveTeachRun(const TeachRun& run, const std::filesystem::path& dir);

// Builds the map of a teach run with the back-ends named by `perception` and, when the
// run names a goal instance with instance images, stores the goal node (docs/reference.md §9.1: the
// node of the last image with the largest IoU with the goal instance's mask).
TopoMap buildMapForTeachRun(const TeachRun& run, const perception::PerceptionConfig& perception,
                            const MapBuildConfig& config, const BuildProgress& progress = {});

}  // namespace tango::topomap
