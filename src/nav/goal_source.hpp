#pragma once
// Where each step's goal mask comes from (a GoalSource), behind one interface: the
// Navigator never branches on the kind. makeGoalSource switches on the config's
// goal_source: gt-metric and gt-topological use simulator knowledge (instance ids, a
// geodesic oracle), topological only the map and the perception back-ends.
#include <memory>
#include <optional>

#include "core/camera.hpp"
#include "core/categories.hpp"
#include "core/geometry.hpp"
#include "core/observation.hpp"
#include "nav/nav_config.hpp"
#include "nav/nav_goal.hpp"
#include "nav/nav_map.hpp"
#include "perception/segments.hpp"
#include "topomap/goal_mask.hpp"

namespace tango::nav {

// Simulator geodesics for gt-metric (eval binds them to the navmesh and the run's goal).
class GeodesicOracle {
 public:
  virtual ~GeodesicOracle() = default;
  virtual std::optional<Vec3d> snap(const Vec3d& p) = 0;  // nearest navigable point, world
  virtual double geodesicToGoal(const Vec3d& p) = 0;      // metres, +inf if unreachable
};

// What a goal source sees of one step.
struct GoalFrame {
  const Observation& obs;                // rgb, depth (metres, 0 = none), instances (simulator)
  const perception::Segments& segments;  // the view's segments (empty unless needsSegments())
  const Intrinsics& intrinsics;          // of obs
  double camera_height_m = 0.0;          // above the agent base
  const std::optional<Pose>& pose;       // simulator agent pose (gt-metric)
};

struct GoalStep {
  topomap::GoalMask mask;  // per-pixel costs, per-segment costs, (segment, node) pairs, lost
  LocalizationStatus status = LocalizationStatus::kLocalized;
  std::optional<int> image;        // teach-image estimate (topological)
  std::optional<double> confidence;  // how sure the localiser is of it, [0, 1] (topological)
  std::optional<int> path_length;  // graph path length to the goal from the closest associated object
  bool at_goal_image = false;      // localised within loc_radius images of the goal's teach image with the
                                   // goal seen (gt sources: the goal object visible)
  cv::Mat goal_pixels;             // CV_8UC1 nonzero where the goal is seen (topological: the segments of
                                   // path length 0); empty when not seen
};

class GoalSource {
 public:
  virtual ~GoalSource() = default;
  // Whether step() needs the view's segments (the Navigator segments only then).
  virtual bool needsSegments() const = 0;
  // Whether RoboHop steers by the mask's (segment, node) pairs (else by instance ids).
  virtual bool pairsSteer() const = 0;
  virtual GoalStep step(const GoalFrame& frame) = 0;
  // A new episode towards the same goal; `start_image` seeds the localiser (none: search
  // the whole map first).
  virtual void reset(std::optional<int> start_image) = 0;
};

// What makeGoalSource needs beyond the config; pointers are not owned and must outlive
// the source.
struct GoalSourceContext {
  const NavMap* map = nullptr;                      // gt-topological (built from instance ids), topological
  const InstanceCategories* categories = nullptr;   // gt sources: ceilings and excluded categories
  GeodesicOracle* geodesic = nullptr;               // gt-metric
};

// tango::Error when the kind's needs are missing (a map, the oracle, a goal instance) or
// the goal is not in the map.
std::unique_ptr<GoalSource> makeGoalSource(const NavigatorConfig& config, const GoalSourceContext& context,
                                           const NavGoal& goal, std::optional<int> start_image);

}  // namespace tango::nav
