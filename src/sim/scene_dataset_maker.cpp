#include "sim/scene_dataset_maker.hpp"

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "sim/episode_generator.hpp"
#include "sim/json_fields.hpp"

namespace tango::sim {
namespace fs = std::filesystem;

std::string storedScenesRoot(const fs::path& dataset_dir, const fs::path& scenes_root) {
  const fs::path root = fs::absolute(scenes_root).lexically_normal();
  const fs::path rel = root.lexically_relative(fs::absolute(dataset_dir).lexically_normal());
  return rel.empty() ? root.string() : rel.string();
}

DatasetIndex makeSceneDataset(const fs::path& out, const std::vector<SceneFiles>& scenes, const fs::path& scenes_root,
                              const DatasetConfig& config, const DatasetProgress& progress) {
  config.validate();
  checkDatasetOutput(out);
  require(!scenes.empty(), "dataset: no scenes given");
  std::vector<SceneRef> refs;
  for (const SceneFiles& files : scenes) {
    refs.push_back(files.ref(scenes_root, config.mesh_import));
    for (const std::string* p : {&refs.back().mesh_path, &refs.back().semantic_mesh_path, &refs.back().semantic_table_path})
      require(p->empty() || (fs::path(*p).is_relative() && p->rfind("..", 0) != 0),
              "scene '{}': file '{}' lies outside the scenes root '{}': expected a root above every scene file",
              files.name, *p, scenes_root.string());
  }
  AtomicDir tmp(out);
  DatasetIndex index;
  index.kind = "scenes";
  index.seed = config.seed;
  index.episodes_per_scene = config.episodes_per_house;
  index.scenes_root = storedScenesRoot(out, scenes_root);
  index.config_json = configToJson(config).dump();

  const std::size_t n = scenes.size();
  std::vector<std::optional<std::vector<std::string>>> made(n);
  std::vector<std::uint64_t> fingerprints(n, 0);
  std::vector<std::string> why(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    try {
      SceneRef ref = refs[k];
      const Scene scene = loadScene(ref.resolvedAgainst(scenes_root));
      ref.fingerprint = fingerprints[k] = scene.fingerprint();
      made[k] = makeSceneEpisodes(tmp.path(), scene, ref, scenes[k].name, deriveSeed(config.seed, k), config, progress);
    } catch (const Error& e) {
      why[k] = e.what();
    }
  });
  for (std::size_t k = 0; k < n; ++k) {
    if (made[k]) {
      index.scenes.push_back({scenes[k].name, fingerprints[k], static_cast<int>(made[k]->size())});
      index.episodes.insert(index.episodes.end(), made[k]->begin(), made[k]->end());
    } else {
      spdlog::warn("scene '{}' skipped: {}", scenes[k].name, why[k]);
      index.skipped_scenes.push_back({scenes[k].name, why[k]});
    }
  }
  if (index.scenes.empty()) {
    std::vector<std::string> reasons;
    for (const auto& s : index.skipped_scenes) reasons.push_back(fmt::format("'{}': {}", s.name, s.reason));
    fail("dataset: none of the {} scenes could host {} episodes: {}", n, config.episodes_per_house,
         fmt::join(reasons, "; "));
  }
  std::sort(index.episodes.begin(), index.episodes.end());
  saveDatasetIndex(tmp.path(), index);
  tmp.commit();
  return index;
}

}  // namespace tango::sim
