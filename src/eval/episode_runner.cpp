#include "eval/episode_runner.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <unordered_map>

#include "control/controller_vis.hpp"
#include "control/robohop_controller.hpp"
#include "control/tango_controller.hpp"
#include "core/error.hpp"
#include "eval/recorder.hpp"
#include "perception/depth_source.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"
#include "sim/agent.hpp"
#include "topomap/global_planner.hpp"
#include "topomap/gt_topological.hpp"
#include "topomap/map_builder.hpp"

namespace tango::eval {

RunGoal runGoal(const sim::Episode& episode, const sim::NavMesh& navmesh, const std::string& difficulty,
                const std::string& goals) {
  const sim::Difficulty d = sim::parseDifficulty(difficulty);
  RunGoal g;
  if (goals == "teach") {
    g.position = episode.goal_position;
    g.instance_id = episode.goal_instance_id;
    g.image = static_cast<int>(episode.teach_poses.size()) - 1;
    g.start_index = episode.start(d).index;
    return g;
  }
  require(goals == "alt", "goals '{}': expected teach or alt", goals);
  require(episode.alt_goal.has_value(), "episode '{}' has no alt goal", episode.id);
  const sim::AltGoal& alt = *episode.alt_goal;
  g.position = alt.position;
  g.instance_id = alt.instance_id;
  g.image = alt.image_index;
  // docs/reference.md §14.1: the start is the teach pose closest to 3 / 5 m geodesic from the alt goal.
  if (d == sim::Difficulty::kFull) return g;
  std::vector<double> dist;
  dist.reserve(episode.teach_poses.size());
  for (const Pose& p : episode.teach_poses) dist.push_back(navmesh.geodesicDistance(p.position, alt.position));
  g.start_index = sim::closestStartIndex(dist, d == sim::Difficulty::kEasy ? 3.0 : 5.0);
  return g;
}

namespace {

// Geodesic distances to a fixed goal, memoised on a 2 cm grid: gt-metric asks for
// hundreds of nearby navmesh points per step and the robot moves a few cm per step.
class GeodesicCache {
 public:
  GeodesicCache(const sim::NavMesh& navmesh, Vec3d goal) : navmesh_(navmesh), goal_(std::move(goal)) {}
  double operator()(const Vec3d& p) {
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

 private:
  const sim::NavMesh& navmesh_;
  Vec3d goal_;
  std::unordered_map<std::uint64_t, double> cache_;
};

std::vector<control::SegmentCost> toControlSegments(const std::vector<topomap::SegmentCost>& in) {
  std::vector<control::SegmentCost> out;
  out.reserve(in.size());
  for (const auto& s : in) out.push_back({s.cost, s.centroid.x(), s.centroid.y()});
  return out;
}

}  // namespace

// Maps and perception of the topological goal sources, built on first use.
struct EpisodeRunner::Maps {
  std::optional<topomap::TopoMap> gt_map;
  std::optional<topomap::TopoMap> predicted_map;
  std::unique_ptr<perception::Segmenter> segmenter;
  std::unique_ptr<perception::SegmentMatcher> matcher;
  std::unique_ptr<perception::DepthSource> depth;
  std::unique_ptr<perception::Traversability> traversability;
  std::unique_ptr<perception::Traversability> gt_traversability;
};

EpisodeRunner::EpisodeRunner(const World& world, const sim::Episode& episode, const std::vector<Observation>& teach,
                             const EvalConfig& config)
    : world_(world), episode_(episode), teach_(teach), config_(config), maps_(std::make_unique<Maps>()) {
  perception::PerceptionContext robot{episode.robot_camera, &world.scene};
  maps_->gt_traversability = perception::makeTraversability(perception::PerceptionConfig{}, robot);
}

EpisodeRunner::~EpisodeRunner() = default;

EpisodeResult EpisodeRunner::run(const RunKey& key, RunTrace* trace) {
  const auto t0 = std::chrono::steady_clock::now();
  EpisodeResult r;
  try {
    r = runOrThrow(key, trace);
  } catch (const Error& e) {
    r = EpisodeResult{};
    r.key = key;
    r.outcome = Outcome::kError;
    r.error = e.what();
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

EpisodeResult EpisodeRunner::runOrThrow(const RunKey& key, RunTrace* trace) {
  const sim::NavMesh& navmesh = world_.navmesh;
  const RunGoal goal = runGoal(episode_, navmesh, key.difficulty, key.goals);
  const CameraConfig& camera = episode_.robot_camera;
  const bool no_gt = key.goal_source == "no-gt";
  EpisodeResult result;
  result.key = key;
  result.perception = no_gt ? config_.perception_preset : "gt";

  // Goal source for this run.
  const perception::PerceptionContext teach_ctx{episode_.teach_camera, &world_.scene};
  const perception::PerceptionContext robot_ctx{camera, &world_.scene};
  std::optional<topomap::GtTopologicalGoal> gt_topological;
  std::optional<topomap::TopologicalGoalSource> topological;
  if (key.goal_source == "gt-topological") {
    if (!maps_->gt_map) {
      const perception::PerceptionConfig gt;
      const auto seg = perception::makeSegmenter(gt, teach_ctx);
      const auto match = perception::makeSegmentMatcher(gt, teach_ctx);
      topomap::MapMetadata meta;
      meta.camera = episode_.teach_camera;
      meta.perception = gt;
      meta.source = episode_.id;
      maps_->gt_map = topomap::buildMap(teach_, *seg, *match, config_.map, meta);
    }
    gt_topological.emplace(maps_->gt_map->graph, goal.instance_id,
                           world_.scene.instancesOfCategories(sim::badGoalCategories()));
  } else if (no_gt) {
    if (!maps_->predicted_map) {
      maps_->segmenter = perception::makeSegmenter(config_.perception, teach_ctx);
      maps_->matcher = perception::makeSegmentMatcher(config_.perception, teach_ctx);
      topomap::MapMetadata meta;
      meta.camera = episode_.teach_camera;
      meta.perception = config_.perception;
      meta.source = episode_.id;
      maps_->predicted_map = topomap::buildMap(teach_, *maps_->segmenter, *maps_->matcher, config_.map, meta);
      // Query-time back-ends see the robot camera.
      maps_->segmenter = perception::makeSegmenter(config_.perception, robot_ctx);
      maps_->depth = perception::makeDepthSource(config_.perception, robot_ctx);
      maps_->traversability = perception::makeTraversability(config_.perception, robot_ctx);
    }
    const cv::Mat goal_mask = teach_.at(goal.image).instances == static_cast<int>(goal.instance_id);
    const auto goal_node = topomap::selectGoalNode(*maps_->predicted_map, goal.image, goal_mask);
    require(goal_node.has_value(), "could not find the goal node: no segment of teach image {} overlaps instance {}",
            goal.image, goal.instance_id);
    topological.emplace(*maps_->predicted_map, *maps_->matcher, goal_node->node, config_.topological,
                        goal.start_index);
  } else {
    require(key.goal_source == "gt-metric", "goal source '{}': expected gt-metric, gt-topological or no-gt",
            key.goal_source);
  }
  GeodesicCache geodesic(navmesh, goal.position);
  const std::vector<std::uint32_t> gt_metric_excluded =
      world_.scene.instancesOfCategories(config_.gt_metric.excluded_categories);
  const auto snap = [&](const Vec3d& p) { return navmesh.snap(p); };

  // Controller.
  const bool tango = key.controller != "robohop";
  control::TangoControllerConfig tango_config = config_.tango;
  tango_config.auto_switch = key.controller == "tango";
  tango_config.bev.camera_height_m = camera.height_m;  // the BEV's floor is where the robot's camera says
  std::optional<control::TangoController> tango_controller;
  std::optional<control::RoboHopController> robohop_controller;
  if (tango)
    tango_controller.emplace(tango_config, control::controllerIntrinsics(camera, tango_config.reference_compat));
  else
    robohop_controller.emplace(config_.robohop, config_.tango.reference_compat);
  const Intrinsics intrinsics = Intrinsics::fromConfig(camera);

  sim::Agent agent(navmesh, episode_.teach_poses.at(goal.start_index));
  result.start_geodesic_m = navmesh.geodesicDistance(agent.pose().position, goal.position);
  std::vector<Vec3d> positions{agent.pose().position};
  int fallback_steps = 0, lost_steps = 0;
  Observation obs;
  for (int step = 0;; ++step) {
    const double d = navmesh.geodesicDistance(agent.pose().position, goal.position);
    result.final_geodesic_m = d;
    if (d <= config_.success_distance_m) {
      result.outcome = Outcome::kSuccess;
      break;
    }
    if (step == key.max_steps) {
      result.outcome = Outcome::kExceededSteps;
      break;
    }
    world_.renderer.render(agent.pose(), camera, obs);

    control::ControlInput input;
    cv::Mat segment_ids;
    topomap::GoalMask goal_mask;
    if (no_gt) {
      const perception::Segments segments = maps_->segmenter->segment(obs);
      goal_mask = topological->step(obs, segments);
      lost_steps += goal_mask.lost ? 1 : 0;
      input.depth = maps_->depth->depth(obs);
      input.traversable = maps_->traversability->traversable(obs, segments, input.depth);
      input.segments = toControlSegments(goal_mask.pairs);
      if (trace && trace->recorder) segment_ids = segments.labelImage() + 1;
    } else {
      if (gt_topological) {
        goal_mask = gt_topological->goalMask(obs.instances);
      } else {
        const topomap::GtMetricView view{obs.instances,
                                         obs.depth,
                                         intrinsics,
                                         worldFromCamera(agent.pose(), camera.height_m),
                                         agent.pose().position,
                                         gt_metric_excluded};
        goal_mask = topomap::gtMetricGoalMask(
            view, snap, [&](const Vec3d& p) { return geodesic(p); }, config_.gt_metric);
      }
      input.depth = obs.depth;
      input.traversable = maps_->gt_traversability->traversable(obs, perception::Segments{}, obs.depth);
      input.instances = obs.instances;
      segment_ids = obs.instances;
    }
    input.goal_mask = goal_mask.costs;

    const control::ControlOutput out = tango ? tango_controller->step(input) : robohop_controller->step(input);
    if (tango && out.acting == control::ActingController::kRoboHop) ++fallback_steps;
    if (trace) trace->acting.push_back(out.acting);
    if (trace && trace->recorder) {
      StepPanelInputs panel{obs.rgb, segment_ids, goal_mask.costs, input.traversable, cv::Mat(), ""};
      if (tango && out.tango.bev.free.data) {
        cv::cvtColor(control::renderControlDebug(out, tango_config.bev, 3), panel.controller, cv::COLOR_RGB2BGR);
      }
      panel.caption = fmt::format("step {} {} d={:.2f}m", step, control::toString(out.acting), d);
      trace->recorder->add(composeStepPanel(panel));
    }
    const sim::StepResult moved = agent.apply(out.command);
    result.collisions += moved.collided ? 1 : 0;
    positions.push_back(agent.pose().position);
    ++result.steps;
  }
  result.path_length_m = pathLength(positions);
  result.spl = spl(result.success(), result.start_geodesic_m, result.path_length_m);
  result.fallback_fraction = result.steps > 0 ? static_cast<double>(fallback_steps) / result.steps : 0.0;
  result.lost_fraction = result.steps > 0 ? static_cast<double>(lost_steps) / result.steps : 0.0;
  if (trace) {
    trace->positions = std::move(positions);
    trace->goal_position = goal.position;
  }
  return result;
}

}  // namespace tango::eval
