#pragma once
// habitat-lab's episode files (`<split>.json.gz` or `content/<scene>.json.gz`, gzip'ed
// JSON, or plain .json), read without habitat:
//   {"episodes": [{"episode_id", "scene_id": ".../<id>.basis.glb", "start_position": [x,y,z],
//                  "start_rotation": [x,y,z,w], "goals": [{"position": [x,y,z],
//                  "object_id"?, "view_points"?: [{"agent_state": {"position": [x,y,z]}}]}],
//                  "goal_object_id"?, "object_category"?, ...}],
//    "goals"?: {"<scene file>_<object id>": goal}, "goals_by_category"?: {"<scene file>_<category>": [goal]}}
// PointNav/ImageNav episodes carry their goals; InstanceImageNav episodes name one in the
// top-level "goals" (by goal_object_id), ObjectNav episodes a category in
// "goals_by_category". Positions are habitat world coordinates (y up); rotations
// quaternions as habitat-lab stores them, [x, y, z, w].
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tango::sim {

struct HabitatGoal {
  Vec3d position = Vec3d::Zero();          // the goal point (objects: their centre)
  std::optional<std::uint32_t> object_id;  // the goal object's semantic id, if the file names one
  std::vector<Vec3d> view_points;          // navigable points to reach it from (objects)
};

struct HabitatEpisode {
  std::string id;        // "<scene>_<episode_id>": unique across scenes
  std::string scene_id;  // as in the file
  std::string scene;     // scene name: the scene file's name up to its first '.'
  Vec3d start_position = Vec3d::Zero();
  double start_yaw_rad = 0.0;       // heading of start_rotation (yawOfQuaternion)
  std::string category;             // object_category, "" if absent
  std::vector<HabitatGoal> goals;   // at least one
};

// tango::Error naming the file (and the episode index) if it is missing, not gzip/JSON,
// lacks "episodes", or an episode lacks scene_id, start_position, start_rotation or any
// goal with a finite position (after the top-level goal tables).
std::vector<HabitatEpisode> readHabitatEpisodes(const std::filesystem::path& file);

}  // namespace tango::sim
