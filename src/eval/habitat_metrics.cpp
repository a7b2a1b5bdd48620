#include "eval/habitat_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "eval/metrics.hpp"

namespace tango::eval {

double softSpl(double start_distance_m, double final_distance_m, double travelled_m) {
  require(std::isfinite(start_distance_m) && start_distance_m >= 0.0,
          "soft_spl: start distance {} m: expected finite and >= 0", start_distance_m);
  require(!std::isnan(final_distance_m) && final_distance_m >= 0.0,
          "soft_spl: final distance {} m: expected >= 0 (+inf when unreachable)", final_distance_m);
  require(std::isfinite(travelled_m) && travelled_m >= 0.0, "soft_spl: travelled {} m: expected finite and >= 0",
          travelled_m);
  if (start_distance_m == 0.0) return 1.0;
  const double soft_success = std::max(0.0, 1.0 - final_distance_m / start_distance_m);
  return soft_success * start_distance_m / std::max(start_distance_m, travelled_m);
}

HabitatMetrics habitatMetrics(const std::vector<Vec3d>& positions, const DistanceToGoal& distance_to_goal,
                              double success_distance_m) {
  require(!positions.empty(), "habitat metrics: empty trajectory: expected the start position at least");
  require(success_distance_m > 0.0, "habitat metrics: success radius {} m: expected > 0", success_distance_m);
  HabitatMetrics m;
  m.num_steps = static_cast<int>(positions.size()) - 1;
  m.path_length = pathLength(positions);  // checks the positions are finite
  m.start_distance = distance_to_goal(positions.front());
  m.distance_to_goal = distance_to_goal(positions.back());
  const Vec3d& start = positions.front();
  require(std::isfinite(m.start_distance), "habitat metrics: the goal is unreachable from the start ({}, {}, {})",
          start.x(), start.y(), start.z());
  m.success = m.distance_to_goal <= success_distance_m;
  m.spl = spl(m.success, m.start_distance, m.path_length);
  m.soft_spl = softSpl(m.start_distance, m.distance_to_goal, m.path_length);
  return m;
}

}  // namespace tango::eval
