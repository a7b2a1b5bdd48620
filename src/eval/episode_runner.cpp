#include "eval/episode_runner.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "eval/navmesh_oracle.hpp"
#include "eval/recorder.hpp"
#include "nav/navigator.hpp"
#include "nav/step_panel.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "sim/agent.hpp"
#include "topomap/map_builder.hpp"

namespace tango::eval {

RunGoal runGoal(const sim::Episode& episode, const sim::NavMesh& navmesh, sim::Difficulty d, GoalKind goals) {
  RunGoal g;
  if (goals == GoalKind::kTeach) {
    g.position = episode.goal_position;
    g.instance_id = episode.goal_instance_id;
    g.image = static_cast<int>(episode.teach_poses.size()) - 1;
    g.start_index = episode.start(d).index;
    return g;
  }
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

// The Navigator a run drives: its key's controller and goal source on the robot camera.
nav::NavigatorConfig navigatorConfig(const EvalConfig& config, const RunKey& key, const CameraConfig& camera,
                                     bool no_gt) {
  nav::NavigatorConfig n;
  n.controller = key.controller;
  n.goal_source = key.goal_source;
  n.camera = camera;
  n.perception = no_gt ? config.perception : perception::PerceptionConfig{};  // gt: sensor depth, gt traversability
  n.topological = config.topological;
  n.gt_metric = config.gt_metric;
  n.tango = config.tango;
  n.robohop = config.robohop;
  n.lost_recovery = config.lost_recovery;
  n.arrive_distance_m = config.success_distance_m;
  return n;
}

}  // namespace

// Maps and live-frame perception of the episode, built on first use and shared by its runs.
struct EpisodeRunner::Maps {
  std::shared_ptr<const nav::NavMap> gt_map;
  std::shared_ptr<const nav::NavMap> predicted_map;
  std::shared_ptr<const nav::NavPerception> gt_perception;
  std::shared_ptr<const nav::NavPerception> predicted_perception;
};

EpisodeRunner::EpisodeRunner(const World& world, const sim::Episode& episode, const std::vector<Observation>& teach,
                             const EvalConfig& config)
    : world_(world), episode_(episode), teach_(teach), config_(config), maps_(std::make_unique<Maps>()) {
  maps_->gt_perception = std::make_shared<const nav::NavPerception>(
      perception::PerceptionConfig{},
      perception::PerceptionContext{episode.robot_camera, &world.categories, std::nullopt});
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

std::shared_ptr<const nav::NavMap> EpisodeRunner::teachMap(bool gt) {
  std::shared_ptr<const nav::NavMap>& slot = gt ? maps_->gt_map : maps_->predicted_map;
  if (slot) return slot;
  const perception::PerceptionConfig pc = gt ? perception::PerceptionConfig{} : config_.perception;
  const perception::PerceptionContext teach_ctx{episode_.teach_camera, &world_.categories, std::nullopt};
  const auto segmenter = perception::makeSegmenter(pc, teach_ctx);
  auto matcher = perception::makeSegmentMatcher(pc, teach_ctx);
  topomap::MapMetadata meta;
  meta.camera = episode_.teach_camera;
  meta.perception = pc;
  meta.source = episode_.id;
  topomap::TopoMap map = topomap::buildMap(teach_, *segmenter, *matcher, config_.map, meta);
  slot = std::make_shared<const nav::NavMap>(std::move(map), std::move(matcher));
  if (!gt)  // query-time back-ends see the robot camera
    maps_->predicted_perception = std::make_shared<const nav::NavPerception>(
        config_.perception, perception::PerceptionContext{episode_.robot_camera, &world_.categories, std::nullopt});
  return slot;
}

EpisodeResult EpisodeRunner::runOrThrow(const RunKey& key, RunTrace* trace) {
  const sim::NavMesh& navmesh = world_.navmesh;
  const RunGoal goal = runGoal(episode_, navmesh, key.difficulty, key.goals);
  const CameraConfig& camera = episode_.robot_camera;
  const nav::GoalSourceKind source = key.goal_source;
  const bool no_gt = source == nav::GoalSourceKind::kTopological;
  EpisodeResult result;
  result.key = key;
  result.perception = no_gt ? config_.perception_preset : perception::Backend::kGt;
  result.start_image = config_.start_image;

  // The Navigator of this run: gt sources know the goal instance, no-gt finds it in the
  // goal teach image (docs/reference.md §9.1) 
  const nav::NavigatorConfig nav_config = navigatorConfig(config_, key, camera, no_gt);
  NavMeshOracle oracle(navmesh, goal.position);
  std::shared_ptr<const nav::NavMap> map;
  if (source != nav::GoalSourceKind::kGtMetric) map = teachMap(!no_gt);
  const nav::NavContext context{&world_.categories, &oracle, no_gt ? maps_->predicted_perception : maps_->gt_perception};
  const nav::NavGoal nav_goal =
      no_gt ? nav::NavGoal::imageMask(goal.image, teach_.at(goal.image).instances == static_cast<int>(goal.instance_id))
            : nav::NavGoal::instance(goal.instance_id);
  // Known start: the start pose's teach image seeds the localiser (the reference's setup);
  // unknown: the first step searches the whole map, as on a robot.
  const bool known_start = config_.start_image == StartImage::kKnown;
  nav::Navigator navigator(nav_config, map, nav_goal, context,
                           no_gt && known_start ? std::optional<int>(goal.start_index) : std::nullopt);
  const bool tango = nav_config.controller != nav::ControllerKind::kRoboHop;
  control::BevConfig bev = nav_config.tango.bev;  // as the controller draws it
  bev.camera_height_m = camera.height_m;

  sim::Agent agent(navmesh, episode_.teach_poses.at(goal.start_index));
  result.start_geodesic_m = navmesh.geodesicDistance(agent.pose().position, goal.position);
  std::vector<Vec3d> positions{agent.pose().position};
  std::vector<Pose> poses{agent.pose()};
  int fallback_steps = 0, lost_steps = 0, tracked_steps = 0, localized_steps = 0;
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
    nav::NavFrame frame;
    frame.image = obs.rgb;
    frame.depth = obs.depth;
    frame.instances = obs.instances;
    frame.pose = agent.pose();
    const nav::NavStep s = navigator.step(frame);
    lost_steps += s.goal.lost ? 1 : 0;
    tracked_steps += s.localization == nav::LocalizationStatus::kTracked ? 1 : 0;
    if (tango && s.control.acting == control::ActingController::kRoboHop) ++fallback_steps;
    // The localiser's estimate (topological source only; kept from the last match while lost).
    const std::optional<int> teach_image = no_gt ? s.image : std::nullopt;
    const std::optional<int> nearest_image =
        teach_image ? std::optional<int>(nearestTeachPose(episode_.teach_poses, agent.pose(), goal.image))
                    : std::nullopt;
    if (teach_image && std::abs(*teach_image - *nearest_image) <= kLocalizationToleranceImages) ++localized_steps;
    if (trace) {
      trace->acting.push_back(s.control.acting);
      TrajectoryStep& ts = trace->steps.emplace_back();
      ts.pose = agent.pose();
      ts.forward_m = s.displacement.v_m;
      ts.turn_rad = s.displacement.yaw_rad;
      ts.controller = control::toString(s.control.acting);
      if (no_gt) ts.localization = enumName(s.localization);
      ts.teach_image = teach_image;
      if (teach_image) ts.confidence = s.confidence;
      ts.nearest_teach_image = nearest_image;
    }
    if (trace && trace->recorder)
      trace->recorder->add(nav::navStepPanel(
          s, obs.rgb, no_gt ? cv::Mat() : obs.instances, bev,
          fmt::format("step {} {} d={:.2f}m", step, control::toString(s.control.acting), d),
          teach_image ? teach_.at(static_cast<std::size_t>(*teach_image)).rgb : cv::Mat()));
    const sim::StepResult moved = agent.apply(s.displacement);
    result.collisions += moved.collided ? 1 : 0;
    if (trace) trace->steps.back().collided = moved.collided;
    positions.push_back(agent.pose().position);
    poses.push_back(agent.pose());
    ++result.steps;
  }
  result.path_length_m = pathLength(positions);
  result.spl = spl(result.success(), result.start_geodesic_m, result.path_length_m);
  result.fallback_fraction = result.steps > 0 ? static_cast<double>(fallback_steps) / result.steps : 0.0;
  result.lost_fraction = result.steps > 0 ? static_cast<double>(lost_steps) / result.steps : 0.0;
  result.tracked_fraction = result.steps > 0 ? static_cast<double>(tracked_steps) / result.steps : 0.0;
  result.localized_fraction = result.steps > 0 ? static_cast<double>(localized_steps) / result.steps : 0.0;
  if (trace) {
    trace->positions = std::move(positions);
    trace->poses = std::move(poses);
    trace->goal_position = goal.position;
    trace->final_pose = agent.pose();
  }
  return result;
}

}  // namespace tango::eval
