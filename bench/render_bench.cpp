// Renderer and house generator speed, one core. Frames/s = items_per_second of BM_Render*:
// one item is one 320x240 frame with RGB + depth + instance ids, from random poses on the
// free floor of a generated house, one thread.
//   ./build/bench/bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Two builds side by side (ratios that survive a shared machine): bench/render_compare.sh;
// docs/renderer.md has the goals and the last measurements.
// Scan-sized stand-ins, each with cluster culling (clusters:1) and, as the baseline,
// whole-instance culling (clusters:0: the renderer before clusters; the same images):
//  BM_RenderDense/150000: house 1 subdivided to 150k triangles (~5 cm edges, about an
//    HM3D scan's density);
//  BM_RenderBlock/1000000: seven houses side by side, subdivided to 1M triangles at about
//    that density (a scan-sized building: the camera sees about as much as in one house);
//  BM_RenderDense/1000000: house 1 alone subdivided to 1M triangles (~2 cm edges, 6x the
//    density: the worst case, every visible surface sub-pixel).
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include "one_core_main.hpp"
#include "sim/house_generator.hpp"
#include "sim/renderer.hpp"
#include "sim/scene_subdivide.hpp"

namespace {

using tango::Pose;
using tango::Vec3d;
using tango::sim::Scene;

// Poses at random points of room floors that lie outside every furniture box, with
// random headings; deterministic.
std::vector<Pose> floorPoses(const Scene& s, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<const tango::sim::Instance*> floors, furniture;
  for (const auto& inst : s.instances) {
    if (inst.category == "floor") floors.push_back(&inst);
    else if (inst.category != "ceiling" && inst.category != "wall" && inst.category != "rug") furniture.push_back(&inst);
  }
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const auto& b = floors[rng() % floors.size()]->bounds;
    const double x = b.min().x() + 0.3 + unit() * (b.sizes().x() - 0.6);
    const double z = b.min().z() + 0.3 + unit() * (b.sizes().z() - 0.6);
    bool free = true;
    for (const auto* f : furniture)
      if (x > f->bounds.min().x() - 0.15 && x < f->bounds.max().x() + 0.15 && z > f->bounds.min().z() - 0.15 &&
          z < f->bounds.max().z() + 0.15)
        free = false;
    if (free) poses.push_back(Pose{Vec3d(x, 0, z), (unit() * 2 - 1) * 3.14159265358979});
  }
  return poses;
}

void renderFrames(benchmark::State& state, const Scene& scene, double camera_height_m, bool cluster_culling) {
  tango::sim::RenderConfig config;
  config.cluster_culling = cluster_culling;
  const tango::sim::Renderer renderer(scene, config);
  const std::vector<Pose> poses = floorPoses(scene, 256, 42);
  tango::CameraConfig camera;  // 320 x 240, hfov 120
  camera.height_m = camera_height_m;
  tango::Observation obs;
  std::size_t i = 0;
  for (auto _ : state) {
    renderer.render(poses[i++ % poses.size()], camera, obs);
    benchmark::DoNotOptimize(obs.rgb.data);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(scene.triangles.size());
}

void BM_RenderRobotCamera(benchmark::State& state) {
  renderFrames(state, tango::sim::generateHouse(static_cast<std::uint64_t>(state.range(0))), 0.4, true);
}
void BM_RenderMapCamera(benchmark::State& state) { renderFrames(state, tango::sim::generateHouse(1), 1.31, true); }
BENCHMARK(BM_RenderRobotCamera)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderMapCamera)->Arg(1)->Unit(benchmark::kMicrosecond);

// House 1 subdivided to at least range(0) triangles (built once per size).
const Scene& denseHouse(std::size_t triangles) {
  static std::map<std::size_t, Scene> cache;
  auto it = cache.find(triangles);
  if (it == cache.end()) it = cache.emplace(triangles, tango::sim::subdivideToTriangles(tango::sim::generateHouse(1), triangles)).first;
  return it->second;
}
void BM_RenderDense(benchmark::State& state) {
  renderFrames(state, denseHouse(static_cast<std::size_t>(state.range(0))), 0.4, state.range(1) != 0);
}
BENCHMARK(BM_RenderDense)
    ->ArgsProduct({{150000, 1000000}, {1, 0}})
    ->ArgNames({"triangles", "clusters"})
    ->Unit(benchmark::kMicrosecond);

// Houses 1..7 in a row along x, 2 m apart (ids renumbered), subdivided to `triangles`.
const Scene& houseBlock(std::size_t triangles) {
  static std::map<std::size_t, Scene> cache;
  if (auto it = cache.find(triangles); it != cache.end()) return it->second;
  Scene block;
  float x = 0.0f;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) {
    const Scene house = tango::sim::generateHouse(seed);
    const Eigen::AlignedBox3f box = house.bounds();
    const tango::Vec3f shift(x - box.min().x(), 0.0f, 0.0f);
    const auto vertex0 = static_cast<std::uint32_t>(block.vertices.size());
    const std::uint32_t id0 = block.instances.empty() ? 0 : block.instances.back().id;
    for (const auto& v : house.vertices) block.vertices.push_back(v + shift);
    for (const auto& t : house.triangles) block.triangles.push_back({t[0] + vertex0, t[1] + vertex0, t[2] + vertex0});
    for (auto id : house.triangle_instance) block.triangle_instance.push_back(id + id0);
    for (auto inst : house.instances) {
      inst.id += id0;
      block.instances.push_back(inst);
    }
    x += box.sizes().x() + 2.0f;
  }
  block.updateBounds();
  return cache.emplace(triangles, tango::sim::subdivideToTriangles(block, triangles)).first->second;
}
void BM_RenderBlock(benchmark::State& state) {
  renderFrames(state, houseBlock(static_cast<std::size_t>(state.range(0))), 0.4, state.range(1) != 0);
}
BENCHMARK(BM_RenderBlock)
    ->ArgsProduct({{1000000}, {1, 0}})
    ->ArgNames({"triangles", "clusters"})
    ->Unit(benchmark::kMicrosecond);

void BM_GenerateHouse(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state) {
    Scene s = tango::sim::generateHouse(seed++ % 16);
    benchmark::DoNotOptimize(s.vertices.data());
  }
}
BENCHMARK(BM_GenerateHouse)->Unit(benchmark::kMillisecond);

void BM_RendererSetup(benchmark::State& state) {
  const Scene& scene = state.range(0) == 0 ? denseHouse(0) : denseHouse(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    tango::sim::Renderer renderer(scene);
    benchmark::DoNotOptimize(&renderer);
  }
  state.counters["triangles"] = static_cast<double>(scene.triangles.size());
}
BENCHMARK(BM_RendererSetup)->Arg(0)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
