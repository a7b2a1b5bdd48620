// NavMesh hot paths on a house-sized scene: build, geodesic distance (goal: median
// <= 20 µs), tryStep, snap. Run with --benchmark_repetitions=5 and read the medians.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "../tests/sim/nav_fixtures.hpp"  // floor / box helpers shared with the tests
#include "sim/navmesh.hpp"

namespace {

using tango::Vec3d;
using tango::Vec3f;
using tango::sim::NavMesh;

// 12×10 m floor with outer walls, three interior walls with 1 m door gaps and some
// furniture-sized boxes: a small flat's worth of polygons.
tango::sim::Scene houseScene() {
  tango::sim::Scene s;
  s.source = "bench house";
  namespace t = tango::test;
  t::addFloor(s, 0, 0, 12, 10, 0, 1);
  const float h = 2.5f, w = 0.1f;
  t::addBox(s, {0, 0, 0}, {12, h, w}, 2);
  t::addBox(s, {0, 0, 10 - w}, {12, h, 10}, 2);
  t::addBox(s, {0, 0, 0}, {w, h, 10}, 2);
  t::addBox(s, {12 - w, 0, 0}, {12, h, 10}, 2);
  t::addBox(s, {5, 0, 0}, {5 + w, h, 4}, 2);  // room wall, door at z in [4, 5]
  t::addBox(s, {5, 0, 5}, {5 + w, h, 10}, 2);
  t::addBox(s, {5, 0, 6}, {8, h, 6 + w}, 2);  // door at x in [8, 9]
  t::addBox(s, {9, 0, 6}, {12, h, 6 + w}, 2);
  t::addBox(s, {1, 0, 1}, {2.2f, 0.75f, 1.8f}, 2);      // table
  t::addBox(s, {2, 0, 7}, {4, 0.5f, 9}, 2);             // bed
  t::addBox(s, {7, 0, 2}, {9, 0.9f, 3}, 2);             // sofa
  t::addBox(s, {10.5f, 0, 8}, {11.5f, 1.2f, 9.5f}, 2);  // cabinet
  t::addInstances(s);
  return s;
}

const NavMesh& houseNavMesh() {
  static const NavMesh nav = NavMesh::build(houseScene());
  return nav;
}

void BM_NavMeshBuild(benchmark::State& state) {
  const auto scene = houseScene();
  for (auto _ : state) benchmark::DoNotOptimize(NavMesh::build(scene));
}
BENCHMARK(BM_NavMeshBuild)->Unit(benchmark::kMillisecond);

// Random point pairs on the same island, as episode start/goal queries are.
std::vector<std::pair<Vec3d, Vec3d>> pointPairs(const NavMesh& nav, int n) {
  std::vector<std::pair<Vec3d, Vec3d>> pairs;
  for (std::uint64_t seed = 0; static_cast<int>(pairs.size()) < n; seed += 2) {
    const Vec3d a = nav.randomPoint(seed), b = nav.randomPoint(seed + 1);
    if (nav.island(a) == nav.island(b)) pairs.emplace_back(a, b);
  }
  return pairs;
}

void BM_GeodesicDistance(benchmark::State& state) {
  const NavMesh& nav = houseNavMesh();
  const auto pairs = pointPairs(nav, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % pairs.size()];
    benchmark::DoNotOptimize(nav.geodesicDistance(a, b));
  }
}
BENCHMARK(BM_GeodesicDistance);

// Baseline: the straight-line distance for the same pairs (loop and memory overhead).
void BM_EuclideanBaseline(benchmark::State& state) {
  const auto pairs = pointPairs(houseNavMesh(), 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % pairs.size()];
    benchmark::DoNotOptimize((a - b).norm());
  }
}
BENCHMARK(BM_EuclideanBaseline);

void BM_TryStep(benchmark::State& state) {
  const NavMesh& nav = houseNavMesh();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::vector<std::pair<Vec3d, Vec3d>> moves;
  for (std::uint64_t seed = 0; seed < 1024; ++seed) {
    const Vec3d p = nav.randomPoint(seed);
    const double a = angle(rng);
    moves.emplace_back(p, p + 0.25 * Vec3d(std::sin(a), 0.0, std::cos(a)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [from, to] = moves[i++ % moves.size()];
    benchmark::DoNotOptimize(nav.tryStep(from, to));
  }
}
BENCHMARK(BM_TryStep);

void BM_Snap(benchmark::State& state) {
  const NavMesh& nav = houseNavMesh();
  std::vector<Vec3d> points;
  for (std::uint64_t seed = 0; seed < 1024; ++seed) points.push_back(nav.randomPoint(seed) + Vec3d(0.0, 0.3, 0.0));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(nav.snap(points[i++ % points.size()]));
}
BENCHMARK(BM_Snap);

void BM_TopDownGrid(benchmark::State& state) {
  const NavMesh& nav = houseNavMesh();
  const double y = nav.randomPoint(0).y();
  for (auto _ : state) benchmark::DoNotOptimize(nav.topDownGrid(0, 0, 12, 10, 0.05, y));
}
BENCHMARK(BM_TopDownGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
