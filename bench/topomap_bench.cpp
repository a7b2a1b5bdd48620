// Topological map hot paths on a generated 140-image teach run at 320×240 (the longest
// teach run of the reference's episode set, docs/reference.md §2.2): map build per image with gt
// perception, the per-step goal (localise + plan lookup + goal mask) with perception
// excluded and included, the ground-truth goal sources, and the map's memory.
#include <benchmark/benchmark.h>

#include <memory>

#include "perception/gt/gt_backends.hpp"
#include "topomap/gt_metric.hpp"
#include "topomap/gt_topological.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/synthetic_teach_run.hpp"
#include "topomap/topological_goal.hpp"

namespace tango::topomap {
namespace {

constexpr int kImages = 140;
constexpr int kStepsPerImage = 4;  // 0.05 m/step against ~0.2 m between teach images

struct Fixture {
  SyntheticTeachRun run;
  std::unique_ptr<perception::Segmenter> segmenter = perception::makeGtSegmenter({}, {});
  std::unique_ptr<perception::SegmentMatcher> matcher = perception::makeGtSegmentMatcher();
  MapMetadata meta;
  TopoMap map;
  int goal_node = 0;
  // Query views along the run and their perception, computed once.
  std::vector<Observation> views;
  std::vector<perception::Segments> view_segments;
  std::vector<std::shared_ptr<const perception::FrameFeatures>> view_features;

  Fixture() {
    SyntheticTeachConfig c;
    c.image_count = kImages;
    c.with_floor = true;
    run = makeSyntheticTeachRun(c);
    meta.camera.width = c.width;
    meta.camera.height = c.height;
    map = buildMap(run.frames, *segmenter, *matcher, {}, meta);
    const cv::Mat goal_mask = run.frames.back().instances == static_cast<int>(run.goal_instance_id);
    goal_node = selectGoalNode(map, kImages - 1, goal_mask)->node;
    for (int j = 0; j < (kImages - 1) * kStepsPerImage; ++j) {
      views.push_back(renderSyntheticView(run, j * c.step_px / kStepsPerImage));
      view_segments.push_back(segmenter->segment(views.back()));
      view_features.push_back(matcher->extract(views.back(), view_segments.back()));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_MapBuildGt(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, f.meta));
  // Reported as time per teach image (segmentation, Delaunay, matching window of 3).
  state.counters["per_image"] =
      benchmark::Counter(kImages, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MapBuildGt)->Unit(benchmark::kMillisecond);

// One control step of the no-gt / gt-topological flow with the view's segments and
// features given: localise in the window, look up path lengths, paint the mask.
void BM_GoalStepExcludingPerception(benchmark::State& state) {
  const Fixture& f = fixture();
  auto source = std::make_unique<TopologicalGoalSource>(f.map, *f.matcher, f.goal_node, TopologicalGoalConfig{}, 0);
  std::size_t j = 0;
  for (auto _ : state) {
    if (j == f.views.size()) {  // back to the start: a fresh episode
      state.PauseTiming();
      source = std::make_unique<TopologicalGoalSource>(f.map, *f.matcher, f.goal_node, TopologicalGoalConfig{}, 0);
      j = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(source->step(f.view_features[j], f.view_segments[j]));
    ++j;
  }
}
BENCHMARK(BM_GoalStepExcludingPerception)->Unit(benchmark::kMicrosecond);

void BM_GoalStepWithGtPerception(benchmark::State& state) {
  const Fixture& f = fixture();
  auto source = std::make_unique<TopologicalGoalSource>(f.map, *f.matcher, f.goal_node, TopologicalGoalConfig{}, 0);
  std::size_t j = 0;
  for (auto _ : state) {
    if (j == f.views.size()) {
      state.PauseTiming();
      source = std::make_unique<TopologicalGoalSource>(f.map, *f.matcher, f.goal_node, TopologicalGoalConfig{}, 0);
      j = 0;
      state.ResumeTiming();
    }
    const perception::Segments segs = f.segmenter->segment(f.views[j]);
    benchmark::DoNotOptimize(source->step(f.views[j], segs));
    ++j;
  }
}
BENCHMARK(BM_GoalStepWithGtPerception)->Unit(benchmark::kMicrosecond);

// Once per episode: goal target set and 0-1 BFS distances over the whole graph.
void BM_PlanOncePerEpisode(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state)
    benchmark::DoNotOptimize(GlobalPlanner(f.map.graph, goalTargets(f.map.graph, f.goal_node, true)));
  state.counters["nodes"] = f.map.graph.nodeCount();
  state.counters["edges"] = static_cast<double>(f.map.graph.edges().size());
}
BENCHMARK(BM_PlanOncePerEpisode)->Unit(benchmark::kMicrosecond);

void BM_GtTopologicalMask(benchmark::State& state) {
  const Fixture& f = fixture();
  const GtTopologicalGoal goal(f.map.graph, f.run.goal_instance_id);
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(goal.goalMask(f.views[j].instances));
    j = (j + 1) % f.views.size();
  }
}
BENCHMARK(BM_GtTopologicalMask)->Unit(benchmark::kMicrosecond);

// gt-metric maths with trivial snap/geodesic callbacks (the navmesh queries are
// benchmarked with the navmesh): sampling, unprojection, tests, painting.
void BM_GtMetricMaskMaths(benchmark::State& state) {
  const Fixture& f = fixture();
  GtMetricView view;
  view.intrinsics = Intrinsics::fromConfig(f.meta.camera);
  view.world_from_camera = worldFromCamera(Pose{}, 0.4);
  view.agent_position = Vec3d::Zero();
  const SnapFn snap = [](const Vec3d& p) -> std::optional<Vec3d> { return Vec3d(p.x(), 0.0, p.z()); };
  const GeodesicToGoalFn geodesic = [](const Vec3d& p) { return (p - Vec3d(1, 0, -5)).norm(); };
  std::size_t j = 0;
  for (auto _ : state) {
    view.instances = f.views[j].instances;
    view.depth = f.views[j].depth;
    benchmark::DoNotOptimize(gtMetricGoalMask(view, snap, geodesic));
    j = (j + 1) % f.views.size();
  }
}
BENCHMARK(BM_GtMetricMaskMaths)->Unit(benchmark::kMicrosecond);

// Memory of the 140-image map (teach images, masks, graph) as counters; the timing is
// the footprint computation itself and is not meaningful.
void BM_MapMemory140(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t bytes = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bytes = f.map.memoryBytes());
  std::size_t image_bytes = 0;
  for (const auto& im : f.map.images) image_bytes += im.total() * im.elemSize();
  state.counters["total_MiB"] = static_cast<double>(bytes) / (1 << 20);
  state.counters["without_images_MiB"] = static_cast<double>(bytes - image_bytes) / (1 << 20);
  state.counters["graph_KiB"] = static_cast<double>(f.map.graph.memoryBytes()) / 1024;
  state.counters["nodes"] = f.map.graph.nodeCount();
}
BENCHMARK(BM_MapMemory140);

}  // namespace
}  // namespace tango::topomap

BENCHMARK_MAIN();
