#include "sim/dataset_maker.hpp"

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "core/output_dir.hpp"
#include "sim/episode_generator.hpp"
#include "sim/json_fields.hpp"

namespace fs = std::filesystem;

namespace tango::sim {

void DatasetConfig::validate(const ConfigKey& key) const {
  require(houses >= 1 && houses <= 100000, "{} = {}: expected in [1, 100000]", key("houses"), houses);
  require(episodes_per_house >= 1 && episodes_per_house <= 100, "{} = {}: expected in [1, 100]",
          key("episodes_per_house"), episodes_per_house);
  require(max_skipped_houses >= 0, "{} = {}: expected >= 0", key("max_skipped_houses"), max_skipped_houses);
  house.validate(key / "house");
  mesh_import.validate(key / "mesh_import");
  navmesh.validate(key / "navmesh");
  render.validate(key / "render");
  episode.validate(key / "episode");
}

std::vector<std::string> makeHouseEpisodes(const fs::path& dir, std::uint64_t house_seed, const std::string& label,
                                           const DatasetConfig& config, const DatasetProgress& progress) {
  const Scene scene = generateHouse(house_seed, config.house);
  SceneRef ref;
  ref.kind = SceneRef::Kind::kHouse;
  ref.house_seed = house_seed;
  ref.house = config.house;
  ref.fingerprint = scene.fingerprint();
  return makeSceneEpisodes(dir, scene, ref, label, deriveSeed(house_seed, 1), config, progress);
}

std::vector<std::string> makeSceneEpisodes(const fs::path& dir, const Scene& scene, const SceneRef& ref,
                                           const std::string& label, std::uint64_t seed, const DatasetConfig& config,
                                           const DatasetProgress& progress) {
  const NavMesh navmesh = NavMesh::build(scene, config.navmesh);
  const Renderer renderer(scene, config.render);
  const EpisodeSceneContext ctx{scene, navmesh, renderer, ref, label};
  std::vector<Episode> episodes = generateEpisodes(ctx, config.episodes_per_house, seed, config.episode);
  std::vector<std::string> names;
  try {
    for (Episode& e : episodes) {
      const std::vector<Observation> frames = renderTeachRun(renderer, e);
      e.alt_goal = selectAltGoal(scene, navmesh, e, frames, config.episode);
      saveEpisode(dir / e.id, e, frames);
      names.push_back(e.id);
      if (progress) progress();
    }
  } catch (...) {
    for (const auto& n : names) fs::remove_all(dir / n);
    throw;
  }
  return names;
}

void checkDatasetOutput(const fs::path& out) { requireReplaceable(out, kDatasetKind); }

void requireDatasetMadeWith(const fs::path& dir, const DatasetConfig& config, const std::string& kind) {
  const DatasetIndex index = loadDatasetIndex(dir);
  if (index.kind == kind && parseJsonText(index.config_json, "dataset.json config") == configToJson(config)) return;
  const bool same_summary = index.kind == kind && index.episodes_per_scene == config.episodes_per_house &&
                            index.seed == config.seed && (kind != "houses" || index.houses == config.houses);
  fail("dataset '{}' was made with other settings ({}{}, episodes per scene {}, seed {}{}): expected {}{}, episodes per "
       "scene {}, seed {}; use another output folder or remove it",
       dir.string(), index.kind, index.kind == "houses" ? fmt::format(" {}", index.houses) : "", index.episodes_per_scene,
       index.seed, same_summary ? ", other generator settings" : "", kind,
       kind == "houses" ? fmt::format(" {}", config.houses) : "", config.episodes_per_house, config.seed);
}

DatasetIndex makeDataset(const fs::path& out, const DatasetConfig& config, const DatasetProgress& progress) {
  config.validate();
  checkDatasetOutput(out);
  AtomicDir tmp(out, kDatasetKind);
  DatasetIndex index;
  index.seed = config.seed;
  index.houses = config.houses;
  index.episodes_per_scene = config.episodes_per_house;
  index.config_json = configToJson(config).dump();

  std::uint64_t next = 0;
  std::string last_reason = "-";
  while (static_cast<int>(index.house_seeds.size()) < config.houses) {
    const int need = config.houses - static_cast<int>(index.house_seeds.size());
    std::vector<std::optional<std::vector<std::string>>> made(need);
    std::vector<std::string> why(need);
    tbb::parallel_for(0, need, [&](int i) {
      const std::uint64_t k = next + static_cast<std::uint64_t>(i);
      try {
        made[i] = makeHouseEpisodes(tmp.path(), deriveSeed(config.seed, k), fmt::format("house{:04d}", k), config,
                                    progress);
      } catch (const Error& e) {
        why[i] = e.what();
      }
    });
    for (int i = 0; i < need; ++i) {
      const std::uint64_t house_seed = deriveSeed(config.seed, next + static_cast<std::uint64_t>(i));
      if (made[i]) {
        index.house_seeds.push_back(house_seed);
        index.episodes.insert(index.episodes.end(), made[i]->begin(), made[i]->end());
      } else {
        spdlog::warn("house candidate {} (seed {}) skipped: {}", next + i, house_seed, why[i]);
        index.skipped_house_seeds.push_back(house_seed);
        last_reason = why[i];
      }
    }
    next += static_cast<std::uint64_t>(need);
    require(static_cast<int>(index.skipped_house_seeds.size()) <= config.max_skipped_houses,
            "dataset: {} house candidates unusable (more than dataset.max_skipped_houses = {}) with {} of {} houses "
            "made; last reason: {}",
            index.skipped_house_seeds.size(), config.max_skipped_houses, index.house_seeds.size(), config.houses,
            last_reason);
  }
  std::sort(index.episodes.begin(), index.episodes.end());
  saveDatasetIndex(tmp.path(), index);
  tmp.commit();
  return index;
}

}  // namespace tango::sim
