#pragma once
// habitat-lab's navigation measures, in its names, as pure functions of a run's
// trajectory (positions before each step and the final one) and a distance-to-goal
// query (the navmesh geodesic in `tango eval`):
//   distance_to_goal  geodesic distance from the final position to the goal (m)
//   success           distance_to_goal <= success radius (tango has no STOP action: the
//                     episode ends the first time the agent is inside the radius)
//   spl               success · d0 / max(d0, L)            (metrics.hpp spl())
//   soft_spl          max(0, 1 - distance_to_goal / d0) · d0 / max(d0, L)
//   num_steps         actions taken
// with d0 the geodesic distance from the start and L the path length travelled. Unlike
// habitat (3-D displacements) L sums xz displacements: height changes on the navmesh are
// not travel (metrics.hpp pathLength()).
#include <functional>
#include <vector>

#include "core/geometry.hpp"

namespace tango::eval {

// Goal unreachable from a position: +inf (habitat's geodesic for "no path" too).
using DistanceToGoal = std::function<double(const Vec3d& position)>;

struct HabitatMetrics {
  bool success = false;
  double spl = 0;
  double soft_spl = 0;
  double distance_to_goal = 0;  // m, final position; +inf when the goal is unreachable
  double start_distance = 0;    // m, d0
  double path_length = 0;       // m, L
  int num_steps = 0;
};

// soft_spl of one run. 1 when the run started at the goal (d0 = 0, habitat divides by
// zero there); 0 when the final position cannot reach the goal. tango::Error on negative
// or NaN lengths, or an infinite d0 or L.
double softSpl(double start_distance_m, double final_distance_m, double travelled_m);

// All measures of a trajectory (positions[0] = start; one position per step after it).
// tango::Error on an empty trajectory, non-finite positions or a radius <= 0.
HabitatMetrics habitatMetrics(const std::vector<Vec3d>& positions, const DistanceToGoal& distance_to_goal,
                              double success_distance_m);

}  // namespace tango::eval
