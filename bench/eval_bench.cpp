// Steps per second of the whole episode loop (render + goal mask + traversability +
// controller + agent step) on one core (one OpenCV thread), per goal source and
// controller, on a generated house. no-gt is the whole no-gt step with the classical
// back-ends (segment, extract, localise in the 8-image window, plan, goal mask,
// traversability). Each iteration is one run of `kSteps` steps from the hard start (no success
// check shortcut: max_steps = kSteps and a success radius of 0).
#include <benchmark/benchmark.h>

#include "eval/episode_runner.hpp"
#include "sim/episode_generator.hpp"
#include "sim/house_generator.hpp"

namespace tango::eval {
namespace {

constexpr int kSteps = 100;

struct Fixture {
  std::shared_ptr<const World> world;
  sim::Episode episode;
  std::vector<Observation> teach;
  Fixture() {
    sim::EpisodeConfig ec;
    world = std::make_shared<const World>(sim::generateHouse(3), sim::NavMeshConfig{}, sim::RenderConfig{});
    const sim::EpisodeSceneContext ctx{world->scene, world->navmesh, world->renderer, {}, "bench"};
    episode = sim::generateEpisodes(ctx, 1, 7, ec).at(0);
    teach = sim::renderTeachRun(world->renderer, episode);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void runLoop(benchmark::State& state, const char* controller, const char* source) {
  const Fixture& f = fixture();
  EvalConfig config;
  config.success_distance_m = 1e-6;  // never succeed early: every iteration is kSteps steps
  EpisodeRunner runner(*f.world, f.episode, f.teach, config);
  RunKey key{f.episode.id, parseEnum<nav::ControllerKind>(controller), parseEnum<nav::GoalSourceKind>(source),
             sim::Difficulty::kHard, GoalKind::kTeach, kSteps};
  runner.run(key);  // builds the episode's map once (gt-topological, no-gt), outside the timing
  int steps = 0;
  for (auto _ : state) {
    const EpisodeResult r = runner.run(key);
    steps += r.steps;
  }
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["ms/step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

BENCHMARK_CAPTURE(runLoop, tango_gt_metric, "tango", "gt-metric")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runLoop, robohop_gt_metric, "robohop", "gt-metric")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runLoop, tango_gt_topological, "tango", "gt-topological")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runLoop, robohop_gt_topological, "robohop", "gt-topological")->Unit(benchmark::kMillisecond);
// About 10 s per iteration: a fixed count keeps `make bench` short.
BENCHMARK_CAPTURE(runLoop, tango_no_gt_classical, "tango", "no-gt")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(runLoop, robohop_no_gt_classical, "robohop", "no-gt")->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace tango::eval

#include "one_core_main.hpp"
