// Episode dataset generation: one house's episodes (goal/start search only, and complete with
// teach images rendered, alt goal and folder saved), and loading an episode folder back.
// The full 108-episode dataset is timed end to end by bench/dataset_make.sh.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/dataset.hpp"
#include "sim/dataset_maker.hpp"
#include "sim/episode_generator.hpp"

namespace {
namespace fs = std::filesystem;
using namespace tango::sim;

constexpr std::uint64_t kHouseSeed = 0x5EED;

fs::path scratch(const char* name) {
  const fs::path p = fs::temp_directory_path() / "tango_bench" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// House build, navmesh, renderer and the search for 3 episodes (only final images rendered).
void BM_GenerateHouseEpisodes(benchmark::State& state) {
  const DatasetConfig config;
  for (auto _ : state) {
    const Scene scene = generateHouse(kHouseSeed, config.house);
    const NavMesh navmesh = NavMesh::build(scene, config.navmesh);
    const Renderer renderer(scene, config.render);
    const auto episodes = generateEpisodes({scene, navmesh, renderer, SceneRef{}, "bench"}, config.episodes_per_house,
                                           1, config.episode);
    benchmark::DoNotOptimize(episodes.data());
  }
}
BENCHMARK(BM_GenerateHouseEpisodes)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything `tango dataset make` does for one house: the above plus all teach images
// rendered, alt goals and the episode folders written.
void BM_MakeHouseEpisodes(benchmark::State& state) {
  const DatasetConfig config;
  const fs::path dir = scratch("house");
  std::size_t episodes = 0;
  for (auto _ : state) {
    episodes += makeHouseEpisodes(dir, kHouseSeed, "bench", config).size();
  }
  state.counters["episodes"] = benchmark::Counter(static_cast<double>(episodes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MakeHouseEpisodes)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadEpisodeFolder(benchmark::State& state) {
  const fs::path dir = scratch("load");
  const auto names = makeHouseEpisodes(dir, kHouseSeed, "bench", DatasetConfig{});
  for (auto _ : state) {
    const EpisodeFolder folder = loadEpisodeFolder(dir / names.front());
    benchmark::DoNotOptimize(folder.frames.data());
  }
}
BENCHMARK(BM_LoadEpisodeFolder)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
