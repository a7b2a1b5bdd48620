#pragma once
// Poses and frames. World frame: y up (habitat), an agent with yaw 0 looks along -z.
// Camera frame: x right, y down, z forward. Yaw is a rotation about world +y, so a
// positive yaw change turns the agent left (counter-clockwise seen from above).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tango {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec2d = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;

// Agent pose on the floor: position of the base (on the navmesh) and heading.
struct Pose {
  Vec3d position = Vec3d::Zero();  // world, metres
  double yaw_rad = 0.0;            // about world +y; 0 = facing -z

  // Unit vector the agent faces, in the world frame.
  Vec3d forward() const;
};

// Wraps an angle into (-pi, pi].
double wrapAngle(double angle_rad);

// Rigid transform taking agent-base coordinates (x right, y up, z back) to world.
Eigen::Isometry3d worldFromAgent(const Pose& pose);

// Rigid transform taking camera coordinates (x right, y down, z forward) of a camera
// mounted `camera_height_m` above the agent base, looking along the heading, to world.
Eigen::Isometry3d worldFromCamera(const Pose& pose, double camera_height_m);

// A controller's output for one step, in the reference's convention (docs/reference.md §3.3, §11.7):
// v is a displacement along the heading in metres per step; yaw_rad > 0 turns RIGHT.
// sim::Agent applies it as a world-yaw change of -yaw_rad.
struct Command {
  double v_m = 0.0;
  double yaw_rad = 0.0;
};

}  // namespace tango
