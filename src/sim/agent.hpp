#pragma once
// Agent motion of the reference (docs/reference.md §3.3): move v metres along the current heading,
// change the heading, filter the move through the navmesh (sliding).
#include "core/geometry.hpp"
#include "sim/navmesh.hpp"

namespace tango::sim {

class Agent {
 public:
  Agent(const NavMesh& navmesh, Pose start);  // keeps a reference to navmesh
  const Pose& pose() const { return pose_; }
  void setPose(const Pose& pose) { pose_ = pose; }
  // Reference apply_velocity(v, steer): steer_rad > 0 turns LEFT. Returns the filter result.
  StepResult step(double v_m, double steer_rad);
  // Applies a controller Command (yaw_rad > 0 = turn right): step(v_m, -yaw_rad).
  StepResult apply(const Command& command) { return step(command.v_m, -command.yaw_rad); }

 private:
  const NavMesh* navmesh_;
  Pose pose_;
};

}  // namespace tango::sim
