#include "sim/agent.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::sim {

Agent::Agent(const NavMesh& navmesh, Pose start) : navmesh_(&navmesh), pose_(start) {
  require(start.position.allFinite() && std::isfinite(start.yaw_rad),
          "agent start pose ({}, {}, {}), yaw {}: expected finite", start.position.x(), start.position.y(),
          start.position.z(), start.yaw_rad);
}

StepResult Agent::step(double v_m, double steer_rad) {
  require(std::isfinite(v_m) && std::isfinite(steer_rad), "agent step v_m = {}, steer_rad = {}: expected finite", v_m,
          steer_rad);
  // docs/reference.md §3.3: the move uses the heading before the turn; the turn is applied as is.
  const Vec3d target = pose_.position + v_m * pose_.forward();
  const StepResult result = navmesh_->tryStep(pose_.position, target);
  pose_ = Pose{result.position, wrapAngle(pose_.yaw_rad + steer_rad)};
  return result;
}

}  // namespace tango::sim
