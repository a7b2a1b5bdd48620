#include "eval/navmesh_oracle.hpp"

#include <cmath>

namespace tango::eval {

double NavMeshOracle::geodesicToGoal(const Vec3d& p) {
  constexpr double kCell = 0.02;
  const auto q = [&](double v) { return static_cast<std::int64_t>(std::floor(v / kCell)) & 0x1fffff; };
  const std::uint64_t key = (static_cast<std::uint64_t>(q(p.x())) << 42) |
                            (static_cast<std::uint64_t>(q(p.y())) << 21) | static_cast<std::uint64_t>(q(p.z()));
  const auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const double d = navmesh_.geodesicDistance(p, goal_);
  cache_.emplace(key, d);
  return d;
}

topomap::GoalMask gtMetricGoalMask(const topomap::GtMetricView& view, const sim::NavMesh& navmesh,
                                   const Vec3d& goal_position, const topomap::GtMetricConfig& config) {
  return topomap::gtMetricGoalMask(
      view, [&](const Vec3d& p) { return navmesh.snap(p); },
      [&](const Vec3d& p) { return navmesh.geodesicDistance(p, goal_position); }, config);
}

}  // namespace tango::eval
