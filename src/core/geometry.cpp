#include "core/geometry.hpp"

#include <cmath>
#include <numbers>

namespace tango {

Vec3d Pose::forward() const { return {-std::sin(yaw_rad), 0.0, -std::cos(yaw_rad)}; }

double wrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

Eigen::Isometry3d worldFromAgent(const Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.yaw_rad, Vec3d::UnitY()).toRotationMatrix();
  t.translation() = pose.position;
  return t;
}

Eigen::Isometry3d worldFromCamera(const Pose& pose, double camera_height_m) {
  // camera (x right, y down, z forward) -> agent (x right, y up, z back) is Rx(pi).
  Eigen::Isometry3d agent_from_camera = Eigen::Isometry3d::Identity();
  agent_from_camera.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  agent_from_camera.translation() = Vec3d(0.0, camera_height_m, 0.0);
  return worldFromAgent(pose) * agent_from_camera;
}

}  // namespace tango
