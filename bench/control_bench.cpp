// Controller step at 320x240 and each of its stages (docs/reference.md §11), one thread. The scene is
// the synthetic one of the tests (floor, obstacle ahead-left, goal post), so the planner
// does real work. The reference Python controller takes about 165 ms per step on this
// kind of machine; the goal here is <= 0.3 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "control/bev.hpp"
#include "control/cost_map.hpp"
#include "control/goal_point.hpp"
#include "control/grid_planner.hpp"
#include "control/path_smoothing.hpp"
#include "control/robohop_controller.hpp"
#include "control/tango_controller.hpp"

namespace tango::control {
namespace {

// A floor at 0.4 m below the camera, a 0.6 m box ahead-left and a 2 m goal post 3 m ahead.
ControlInput benchInput(const Intrinsics& k) {
  ControlInput in;
  in.depth = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0));
  in.traversable = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(0));
  in.goal_mask = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(100));
  struct Box {
    double x0, x1, z0, z1, h;
    float cost;
  };
  cv::RNG rng(42);
  const Box boxes[] = {{-0.8, 0.1, 1.0, 1.3, 0.6, 100.f}, {0.0, 0.12, 3.0, 3.2, 2.0, 0.f}, {1.2, 1.6, 4.0, 4.4, 1.0, 3.f}};
  for (int r = 0; r < k.height; ++r)
    for (int c = 0; c < k.width; ++c) {
      const double a = (c - k.cx) / k.fx, b = (r - k.cy) / k.fy;
      double best = b > 0 ? 0.4 / b : std::numeric_limits<double>::infinity();
      int hit = b > 0 ? 0 : -1;
      for (int i = 0; i < 3; ++i) {
        const Box& x = boxes[i];
        double t0 = 1e-9, t1 = 1e9;
        auto slab = [&](double s, double lo, double hi) {
          if (s == 0.0) return lo <= 0.0 && 0.0 <= hi;
          double p = lo / s, q = hi / s;
          if (p > q) std::swap(p, q);
          t0 = std::max(t0, p);
          t1 = std::min(t1, q);
          return t0 <= t1;
        };
        if (slab(a, x.x0, x.x1) && slab(1.0, x.z0, x.z1) && slab(b, 0.4 - x.h, 0.4) && t0 < best) {
          best = t0;
          hit = i + 1;
        }
      }
      if (hit < 0 || best > 30) continue;
      // Tiny seeded noise: unique depths, as predicted depth has (no tied farthest pixels).
      in.depth.at<float>(r, c) = static_cast<float>(best * (1.0 + rng.uniform(-1e-5, 1e-5)));
      in.traversable.at<std::uint8_t>(r, c) = hit == 0;
      if (hit > 0) in.goal_mask.at<float>(r, c) = boxes[hit - 1].cost;
    }
  return in;
}

struct Setup {
  Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  ControlInput in = benchInput(k);
  TangoControllerConfig config;
};

void BM_ControllerStep(benchmark::State& state) {
  Setup s;
  s.config.reference_compat = state.range(0) != 0;
  TangoController c(s.config, controllerIntrinsics(CameraConfig{}, s.config.reference_compat));
  ControlOutput out;
  for (auto _ : state) {
    out = c.step(s.in);
    benchmark::DoNotOptimize(out.command);
  }
  state.SetLabel(s.config.reference_compat ? "reference_compat" : "fixed");
  state.counters["path_cells"] = static_cast<double>(out.tango.cells.size());
  state.counters["goal_row"] = out.tango.goal.cell.row;
  state.counters["goal_col"] = out.tango.goal.cell.col;
}
BENCHMARK(BM_ControllerStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Bev(benchmark::State& state) {
  Setup s;
  const BevRays rays = bevRays(s.k, false);
  BevGrids g;
  for (auto _ : state) {
    projectToBev(s.in.depth, s.in.traversable, rays, s.config.bev, false, g);
    benchmark::DoNotOptimize(g.points_used);
  }
}
BENCHMARK(BM_Bev)->Unit(benchmark::kMicrosecond);

void BM_GoalPoint(benchmark::State& state) {
  Setup s;
  for (auto _ : state) benchmark::DoNotOptimize(computeGoalPoint(s.in.depth, s.in.goal_mask, s.k, s.config.bev, false, 99));
}
BENCHMARK(BM_GoalPoint)->Unit(benchmark::kMicrosecond);

void BM_ErosionBlur(benchmark::State& state) {
  Setup s;
  BevGrids g;
  projectToBev(s.in.depth, s.in.traversable, bevRays(s.k, false), s.config.bev, false, g);
  cv::Mat e, cost;
  for (auto _ : state) {
    erodeGrid(g.free, 2, e);
    costFromEroded(e, 5, 1000.0, cost);
    benchmark::DoNotOptimize(cost.data);
  }
}
BENCHMARK(BM_ErosionBlur)->Unit(benchmark::kMicrosecond);

void BM_Dijkstra(benchmark::State& state) {
  Setup s;
  TangoController c(s.config, s.k);
  const ControlOutput out = c.step(s.in);
  GridPlanner planner;
  const auto rule = state.range(0) ? EdgeCostRule::kReferenceLowerIndex : EdgeCostRule::kEnteredCell;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(out.tango.cost, out.tango.start, out.tango.goal.cell, rule).size());
  state.counters["expansions"] = planner.expansions();
  state.counters["path_cells"] = static_cast<double>(out.tango.cells.size());
}
BENCHMARK(BM_Dijkstra)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Worst case for the planner: the goal in the far corner of an all-free grid.
void BM_DijkstraFarCorner(benchmark::State& state) {
  const cv::Mat cost(80, 80, CV_32FC1, cv::Scalar(0));
  GridPlanner planner;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(cost, {0, 40}, {79, 0}, EdgeCostRule::kEnteredCell).size());
  state.counters["expansions"] = planner.expansions();
}
BENCHMARK(BM_DijkstraFarCorner)->Unit(benchmark::kMicrosecond);

void BM_Spline(benchmark::State& state) {
  std::vector<BevCell> cells;
  for (int r = 0; r < 60; ++r) cells.push_back({r, 40 + r / 3});
  SmoothedPath path;
  for (auto _ : state) {
    smoothPath(cells, BevConfig{}, 5, 20, false, path);
    benchmark::DoNotOptimize(path.poses.data());
  }
}
BENCHMARK(BM_Spline)->Unit(benchmark::kMicrosecond);

void BM_RoboHopFromGoalMask(benchmark::State& state) {
  Setup s;
  RoboHopDebug dbg;
  for (auto _ : state)
    benchmark::DoNotOptimize(roboHopCommand(segmentsFromGoalMask(s.in.goal_mask), s.k.width, RoboHopConfig{}, false, dbg));
}
BENCHMARK(BM_RoboHopFromGoalMask)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tango::control

BENCHMARK_MAIN();
