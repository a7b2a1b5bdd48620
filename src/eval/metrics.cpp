#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tango::eval {

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess: return "success";
    case Outcome::kExceededSteps: return "exceeded_steps";
    case Outcome::kError: return "error";
  }
  return "error";
}

Outcome outcomeFromName(const std::string& name) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kExceededSteps, Outcome::kError})
    if (name == outcomeName(o)) return o;
  fail("outcome '{}': expected success, exceeded_steps or error", name);
}

int nearestTeachPose(std::span<const Pose> teach, const Pose& pose, int last) {
  require(!teach.empty(), "nearest teach pose: no teach poses");
  require(last >= 0 && last < static_cast<int>(teach.size()), "nearest teach pose: last {} outside 0..{}", last,
          teach.size() - 1);
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= last; ++i) {
    const Vec3d d = teach[i].position - pose.position;
    const double cost =
        std::hypot(d.x(), d.z()) + kTeachPoseYawWeightMPerRad * std::abs(wrapAngle(teach[i].yaw_rad - pose.yaw_rad));
    if (cost < best_cost) best = i, best_cost = cost;
  }
  return best;
}

double pathLength(const std::vector<Vec3d>& positions) {
  double total = 0.0;
  for (std::size_t i = 1; i < positions.size(); ++i) {
    const Vec3d d = positions[i] - positions[i - 1];
    require(d.allFinite(), "path position {} is not finite", i);
    total += std::hypot(d.x(), d.z());
  }
  return total;
}

double spl(bool success, double shortest_m, double travelled_m) {
  require(std::isfinite(shortest_m) && shortest_m >= 0.0, "spl: shortest path {} m: expected finite and >= 0",
          shortest_m);
  require(std::isfinite(travelled_m) && travelled_m >= 0.0, "spl: travelled {} m: expected finite and >= 0",
          travelled_m);
  if (!success) return 0.0;
  const double denom = std::max(shortest_m, travelled_m);
  return denom > 0.0 ? shortest_m / denom : 1.0;
}

double progress(bool success, double start_geodesic_m, double final_geodesic_m) {
  if (success) return 1.0;
  if (!(start_geodesic_m > 0.0) || !std::isfinite(final_geodesic_m)) return 0.0;
  return std::max(0.0, 1.0 - final_geodesic_m / start_geodesic_m);
}

}  // namespace tango::eval
