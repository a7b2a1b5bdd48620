// The Navigator's step against the sum of its components, called directly on the same
// frames, on one core (one OpenCV thread): gt-metric (goal mask from navmesh geodesics,
// sensor depth, gt traversability, TANGO) and classical no-gt (graph segmentation,
// localise + plan + goal mask, sensor depth, geometric traversability, TANGO). Frames are
// robot-camera views along a generated episode's teach poses (4 per pose, as the agent
// moves 0.05 m per step), rendered once outside the timing.
//
// Each iteration times one component step and one Navigator step on the same frame,
// alternately, so drift on a shared machine hits both alike; the counters give the
// per-step times and the Navigator's overhead in percent.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "control/tango_controller.hpp"
#include "eval/navmesh_oracle.hpp"
#include "eval/world.hpp"
#include "nav/navigator.hpp"
#include "perception/depth_source.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"
#include "sim/episode_generator.hpp"
#include "sim/house_generator.hpp"
#include "topomap/goal_mask.hpp"
#include "topomap/localizer.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/topological_goal.hpp"

namespace tango {
namespace {

constexpr int kViewsPerPose = 4;

struct Fixture {
  std::shared_ptr<const eval::World> world;
  sim::Episode episode;
  std::vector<Observation> teach;
  std::vector<Observation> views;
  std::vector<Pose> poses;
  Fixture() {
    world = std::make_shared<const eval::World>(sim::generateHouse(3), sim::NavMeshConfig{}, sim::RenderConfig{});
    const sim::EpisodeSceneContext ctx{world->scene, world->navmesh, world->renderer, {}, "bench"};
    episode = sim::generateEpisodes(ctx, 1, 7, sim::EpisodeConfig{}).at(0);
    teach = sim::renderTeachRun(world->renderer, episode);
    for (std::size_t i = 0; i + 1 < episode.teach_poses.size(); ++i)
      for (int k = 0; k < kViewsPerPose; ++k) {
        const Pose& a = episode.teach_poses[i];
        const Pose& b = episode.teach_poses[i + 1];
        const double t = static_cast<double>(k) / kViewsPerPose;
        poses.push_back({a.position + t * (b.position - a.position), a.yaw_rad + t * wrapAngle(b.yaw_rad - a.yaw_rad)});
        views.emplace_back();
        world->renderer.render(poses.back(), episode.robot_camera, views.back());
      }
  }
  nav::NavFrame frame(std::size_t j) const {
    nav::NavFrame f;
    f.image = views[j].rgb;
    f.depth = views[j].depth;
    f.instances = views[j].instances;
    f.pose = poses[j];
    return f;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

using Clock = std::chrono::steady_clock;

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Runs `components(j)` and `navigator(j)` on frame j, alternately, and reports both.
template <class Components, class Nav, class Reset>
void compare(benchmark::State& state, Components components, Nav navigator, Reset reset) {
  const std::size_t n = fixture().views.size();
  double parts_s = 0, nav_s = 0;
  std::size_t j = 0;
  for (auto _ : state) {
    if (j == n) {  // back to the start: a fresh episode for both
      reset();
      j = 0;
    }
    const auto t0 = Clock::now();
    components(j);
    const auto t1 = Clock::now();
    navigator(j);
    const auto t2 = Clock::now();
    parts_s += std::chrono::duration<double>(t1 - t0).count();
    nav_s += std::chrono::duration<double>(t2 - t1).count();
    ++j;
  }
  const double steps = static_cast<double>(state.iterations());
  state.counters["components_ms"] = 1e3 * parts_s / steps;
  state.counters["navigator_ms"] = 1e3 * nav_s / steps;
  state.counters["overhead_pct"] = 100.0 * (nav_s / parts_s - 1.0);
}

nav::NavigatorConfig navigatorConfig(nav::GoalSourceKind source, const perception::PerceptionConfig& perception) {
  nav::NavigatorConfig c;
  c.goal_source = source;
  c.camera = fixture().episode.robot_camera;
  c.perception = perception;
  return c;
}

void BM_GtMetricStep(benchmark::State& state) {
  const Fixture& f = fixture();
  const CameraConfig& camera = f.episode.robot_camera;
  const perception::PerceptionConfig gt;
  const perception::PerceptionContext ctx{camera, &f.world->categories};
  const auto depth = perception::makeDepthSource(gt, ctx);
  const auto traversability = perception::makeTraversability(gt, ctx);
  const nav::NavigatorConfig config = navigatorConfig(nav::GoalSourceKind::kGtMetric, gt);
  control::TangoControllerConfig tango = config.tango;
  tango.bev.camera_height_m = camera.height_m;
  auto controller = std::make_unique<control::TangoController>(tango, control::controllerIntrinsics(camera, false));
  const Intrinsics k = Intrinsics::fromConfig(camera);
  const auto excluded = f.world->categories.idsOf(config.gt_metric.excluded_categories);
  auto parts_oracle = std::make_unique<eval::NavMeshOracle>(f.world->navmesh, f.episode.goal_position);
  auto nav_oracle = std::make_unique<eval::NavMeshOracle>(f.world->navmesh, f.episode.goal_position);
  const auto makeNavigator = [&] {
    return std::make_unique<nav::Navigator>(config, nullptr, nav::NavGoal::instance(f.episode.goal_instance_id),
                                            nav::NavContext{&f.world->categories, nav_oracle.get()});
  };
  auto navigator = makeNavigator();
  compare(
      state,
      [&](std::size_t j) {
        const Observation& obs = f.views[j];
        const topomap::GtMetricView view{obs.instances, obs.depth, k, worldFromCamera(f.poses[j], camera.height_m),
                                         f.poses[j].position, excluded};
        const topomap::GoalMask mask = topomap::gtMetricGoalMask(
            view, [&](const Vec3d& p) { return parts_oracle->snap(p); },
            [&](const Vec3d& p) { return parts_oracle->geodesicToGoal(p); }, config.gt_metric);
        control::ControlInput in;
        in.depth = depth->depth(obs);
        in.traversable = traversability->traversable(obs, perception::Segments{}, in.depth);
        in.goal_mask = mask.costs;
        in.instances = obs.instances;
        benchmark::DoNotOptimize(controller->step(in));
      },
      [&](std::size_t j) { benchmark::DoNotOptimize(navigator->step(f.frame(j))); },
      [&] {
        controller->reset();
        navigator->reset();
      });
}
BENCHMARK(BM_GtMetricStep)->Unit(benchmark::kMillisecond)->Iterations(400);

// The classical map of the fixture's teach run, its goal, and the robot-side components
// as the episode runner called them before the Navigator. The benchmarks' argument is the
// matcher's detect_scale in percent: 100 (full-size SIFT) is the baseline of the default.
perception::PerceptionConfig classicalWithDetectScale(int percent) {
  perception::PerceptionConfig c = perception::perceptionPreset("classical");
  c.classical.matcher.detect_scale = percent / 100.0;
  return c;
}

struct ClassicalSetup {
  perception::PerceptionConfig classical;
  std::shared_ptr<const nav::NavMap> map;
  int goal_image = 0, goal_node = 0;
  nav::NavigatorConfig config;
  std::unique_ptr<perception::Segmenter> segmenter;
  std::unique_ptr<perception::DepthSource> depth;
  std::unique_ptr<perception::Traversability> traversability;
  std::unique_ptr<control::TangoController> controller;
  explicit ClassicalSetup(int detect_scale_percent) : classical(classicalWithDetectScale(detect_scale_percent)) {
    const Fixture& f = fixture();
    const CameraConfig& camera = f.episode.robot_camera;
    const perception::PerceptionContext teach_ctx{f.episode.teach_camera, &f.world->categories};
    const perception::PerceptionContext robot_ctx{camera, &f.world->categories};
    auto matcher = perception::makeSegmentMatcher(classical, teach_ctx);
    topomap::MapMetadata meta;
    meta.camera = f.episode.teach_camera;
    meta.perception = classical;
    const auto teach_segmenter = perception::makeSegmenter(classical, teach_ctx);
    map = std::make_shared<const nav::NavMap>(topomap::buildMap(f.teach, *teach_segmenter, *matcher, {}, meta),
                                              std::move(matcher));
    const cv::Mat goal_mask = f.teach.back().instances == static_cast<int>(f.episode.goal_instance_id);
    goal_image = map->map().imageCount() - 1;
    goal_node = topomap::selectGoalNode(map->map(), goal_image, goal_mask)->node;
    config = navigatorConfig(nav::GoalSourceKind::kTopological, classical);
    segmenter = perception::makeSegmenter(classical, robot_ctx);
    depth = perception::makeDepthSource(classical, robot_ctx);
    traversability = perception::makeTraversability(classical, robot_ctx);
    control::TangoControllerConfig tango = config.tango;
    tango.bev.camera_height_m = camera.height_m;
    controller = std::make_unique<control::TangoController>(tango, control::controllerIntrinsics(camera, false));
  }
};

void BM_ClassicalNoGtStep(benchmark::State& state) {
  const Fixture& f = fixture();
  ClassicalSetup c(static_cast<int>(state.range(0)));
  const auto& [classical, map, goal_image, goal_node, config, segmenter, depth, traversability, controller] = c;
  const auto makeSource = [&] {
    return std::make_unique<topomap::TopologicalGoalSource>(map->map(), map->matcher(), goal_node, config.topological,
                                                            0, &map->localization());
  };
  auto source = makeSource();
  auto navigator = std::make_unique<nav::Navigator>(config, map, nav::NavGoal::mapNode(goal_node),
                                                    nav::NavContext{&f.world->categories}, 0);
  compare(
      state,
      [&](std::size_t j) {
        const Observation& obs = f.views[j];
        const perception::Segments segments = segmenter->segment(obs);
        const topomap::GoalMask mask = source->step(obs, segments);
        control::ControlInput in;
        in.depth = depth->depth(obs);
        in.traversable = traversability->traversable(obs, segments, in.depth);
        in.goal_mask = mask.costs;
        std::vector<control::SegmentCost> pairs;
        for (const auto& p : mask.pairs) pairs.push_back({p.cost, p.centroid.x(), p.centroid.y()});
        in.segments = std::move(pairs);
        benchmark::DoNotOptimize(controller->step(in));
      },
      [&](std::size_t j) { benchmark::DoNotOptimize(navigator->step(f.frame(j))); },
      [&] {
        source = makeSource();
        controller->reset();
        navigator->reset(0);
      });
}
BENCHMARK(BM_ClassicalNoGtStep)->ArgName("detect_scale_pct")->Arg(100)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(120);

// The classical no-gt step's parts, each timed on its own over the same frames (one core,
// robot camera): what to attack first. The localiser starts at image 0 as the
// Navigator's does; each counter is the mean per step in milliseconds of this thread's
// CPU time (on a shared machine wall time also counts the other jobs' turns).
void BM_ClassicalNoGtParts(benchmark::State& state) {
  const Fixture& f = fixture();
  ClassicalSetup c(static_cast<int>(state.range(0)));
  const auto& [classical, map, goal_image, goal_node, config, segmenter, depth, traversability, controller] = c;
  const bool use_goal_nbrs = config.topological.planner.use_goal_nbrs;
  const topomap::GlobalPlanner planner(map->map().graph,
                                       topomap::goalTargets(map->map().graph, goal_node, use_goal_nbrs));
  const auto makeLocalizer = [&] {
    const topomap::MapLocalizationData& data = map->localization();
    return std::make_unique<topomap::Localizer>(map->map(), map->matcher(), data.features, goal_image,
                                                config.topological.localizer, 0, data.places);
  };
  auto localizer = makeLocalizer();
  enum Part { kSegment, kFeatures, kLocalize, kGoalMask, kDepth, kTraversability, kController, kParts };
  const char* const names[kParts] = {"segment_ms", "features_ms", "localize_ms", "goal_mask_ms",
                                     "depth_ms",   "traversable_ms", "controller_ms"};
  double seconds[kParts] = {};
  double t = threadCpuSeconds();
  const auto lap = [&](Part p) {
    const double now = threadCpuSeconds();
    seconds[p] += now - t;
    t = now;
  };
  const std::size_t n = f.views.size();
  std::size_t j = 0, lost = 0;
  for (auto _ : state) {
    if (j == n) {
      localizer = makeLocalizer();
      controller->reset();
      j = 0;
    }
    const Observation& obs = f.views[j++];
    t = threadCpuSeconds();
    const perception::Segments segments = segmenter->segment(obs);
    lap(kSegment);
    const auto features = map->matcher().extract(obs, segments);
    lap(kFeatures);
    const topomap::LocalizeResult loc = localizer->localize(obs, features, segments);
    lap(kLocalize);
    const topomap::GoalMask mask = topomap::topologicalGoalMask(segments, loc.matches, planner, loc.lost());
    lap(kGoalMask);
    control::ControlInput in;
    in.depth = depth->depth(obs);
    lap(kDepth);
    in.traversable = traversability->traversable(obs, segments, in.depth);
    lap(kTraversability);
    in.goal_mask = mask.costs;
    std::vector<control::SegmentCost> pairs;
    for (const auto& p : mask.pairs) pairs.push_back({p.cost, p.centroid.x(), p.centroid.y()});
    in.segments = std::move(pairs);
    benchmark::DoNotOptimize(controller->step(in));
    lap(kController);
    lost += loc.lost() ? 1 : 0;
  }
  const double steps = static_cast<double>(state.iterations());
  double total = 0;
  for (int p = 0; p < kParts; ++p) {
    state.counters[names[p]] = 1e3 * seconds[p] / steps;
    total += seconds[p];
  }
  state.counters["sum_ms"] = 1e3 * total / steps;
  state.counters["lost_pct"] = 100.0 * static_cast<double>(lost) / steps;
}
BENCHMARK(BM_ClassicalNoGtParts)->ArgName("detect_scale_pct")->Arg(100)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(120);

}  // namespace
}  // namespace tango

#include "one_core_main.hpp"
