#pragma once
// The simulator's geodesics for the gt-metric goal source: snapping onto a navmesh and
// the geodesic distance to one goal position, memoised on a 2 cm grid (gt-metric asks
// for hundreds of nearby navmesh points per step and the robot moves a few cm per step).
#include <cstdint>
#include <unordered_map>

#include "nav/goal_source.hpp"
#include "sim/navmesh.hpp"
#include "topomap/gt_metric.hpp"

namespace tango::eval {

class NavMeshOracle final : public nav::GeodesicOracle {
 public:
  // Keeps a reference to `navmesh`.
  NavMeshOracle(const sim::NavMesh& navmesh, Vec3d goal) : navmesh_(navmesh), goal_(std::move(goal)) {}
  std::optional<Vec3d> snap(const Vec3d& p) override { return navmesh_.snap(p); }
  double geodesicToGoal(const Vec3d& p) override;

 private:
  const sim::NavMesh& navmesh_;
  Vec3d goal_;
  std::unordered_map<std::uint64_t, double> cache_;
};

// The gt-metric goal mask of a view with the navmesh's snap and (unmemoised) geodesics.
topomap::GoalMask gtMetricGoalMask(const topomap::GtMetricView& view, const sim::NavMesh& navmesh,
                                   const Vec3d& goal_position, const topomap::GtMetricConfig& config = {});

}  // namespace tango::eval
