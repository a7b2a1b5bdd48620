#pragma once
// The episodes the TANGO paper evaluates on, as its reference implementation ships them
// (hm3d_iin_val.zip: 108 HM3D InstanceImageNav validation episodes, 36 scenes × 3):
//   <top>/<scene>_<episode:7 digits>_<goal category>_<goal instance id>_/agent_states.npy
// e.g. hm3d_iin_val/6s7QHgap2fW_0000000_tv_monitor_34_/agent_states.npy. Each npy is a
// numpy object array (pickled, protocol 3) of habitat-sim AgentState, one per teach step:
// `position` a float32[3] array in habitat world coordinates (y up, metres), `rotation` a
// numpy-quaternion (w, x, y, z). The goal instance id is the HM3D semantic id of the goal
// object (its <scene>.semantic.txt id). Read here without Python, numpy or habitat: the
// zip through libzip, the pickle through the restricted reader of pickle_reader.hpp.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace tango::sim {

struct ReferenceEpisode {
  std::string name;                   // folder name without the trailing '_'
  std::string scene;                  // HM3D scene id, e.g. "6s7QHgap2fW"
  int index = 0;                      // episode number within the scene
  std::string category;               // goal category, e.g. "tv_monitor"
  std::uint32_t goal_instance_id = 0; // HM3D semantic id of the goal object
  std::vector<Vec3f> positions;       // per teach step, exactly as stored (float32)
  std::vector<std::array<double, 4>> rotations;  // per teach step: w, x, y, z as stored
  std::vector<Pose> poses;            // per teach step: position, yawOfQuaternion(rotation)
};

// The fields of a folder name "<scene>_<7 digits>_<category>_<id>_" (category may contain
// '_'). tango::Error naming the folder if it does not have that form.
ReferenceEpisode parseReferenceFolderName(const std::string& folder);

// Heading (tango's yaw: 0 faces -z, positive turns left) of the agent's forward axis -z
// rotated by the unit quaternion (w, x, y, z): 2 atan2(y, w) for pure-yaw rotations, as
// 6537 of the reference's 7104 states are (the other 567 are tilted by up to ~10 degrees;
// tango's agent keeps their heading). tango::Error unless the quaternion is finite with norm 1 ± 1e-3
// and its forward axis is within 60 degrees of horizontal.
double yawOfQuaternion(const std::array<double, 4>& wxyz);

// The agent states of one agent_states.npy (its bytes): positions and rotations.
// tango::Error naming `origin` if the npy header is not a 1-D object array, the pickle
// uses anything outside the restricted reader's opcodes or the classes numpy ndarray /
// dtype, habitat_sim AgentState and numpy-quaternion, or a state lacks a float32[3]
// position or a 4-float rotation.
void readAgentStates(const std::string& npy_bytes, const std::string& origin, ReferenceEpisode& out);

// Every episode of the archive, sorted by name (as the reference sorts its folder glob).
// tango::Error naming the archive and member on an unreadable archive, a bad folder name,
// a bad agent_states.npy, a folder listed twice, or an archive with no episode.
std::vector<ReferenceEpisode> readReferenceEpisodes(const std::filesystem::path& zip_file);

}  // namespace tango::sim
