#include "eval/evaluation.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "eval/episode_runner.hpp"
#include "eval/recorder.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "eval/run_figure.hpp"
#include "sim/dataset.hpp"

namespace fs = std::filesystem;

namespace tango::eval {

std::vector<RunKey> runKeysFor(const sim::Episode& episode, const EvalConfig& config) {
  std::vector<RunKey> keys;
  for (const auto& goals : config.goals) {
    if (goals == "alt" && !episode.alt_goal) continue;
    for (const auto& source : config.goal_sources)
      for (const auto& controller : config.controllers)
        for (const auto& difficulty : config.difficulties)
          keys.push_back({episode.id, controller, source, difficulty, goals, config.max_steps});
  }
  return keys;
}

namespace {

// A run's picture name: <controller>_<source>_<difficulty>_<goals>_<steps>.png.
std::string runName(const RunKey& k) {
  return fmt::format("{}_{}_{}_{}_{}", k.controller, k.goal_source, k.difficulty, k.goals, k.max_steps);
}

// The config is part of the results' identity: a resumed run must use the same one.
void checkOrStoreConfig(const fs::path& out_dir, EvalConfig config) {
  const fs::path path = out_dir / "config.yaml";
  const std::string yaml = configToYaml(config);
  if (fs::exists(path)) {
    EvalConfig stored;
    stored.perception = perception::perceptionPreset(config.perception_preset);
    loadYamlFile(stored, path.string());
    // Threads, pictures and where the scenes are do not change results.
    stored.threads = config.threads;
    stored.scenes_root = config.scenes_root;
    stored.pictures = config.pictures;
    stored.record_episodes = config.record_episodes;
    stored.controllers = config.controllers;
    stored.goal_sources = config.goal_sources;
    stored.difficulties = config.difficulties;
    stored.goals = config.goals;
    stored.max_steps = config.max_steps;  // part of every run's key
    require(toJson(fieldsOf(stored)) == toJson(fieldsOf(config)),
            "'{}' holds results of a different configuration (see {}): use another --out folder", out_dir.string(),
            path.string());
    return;
  }
  writeFileAtomic(path, yaml);
}

}  // namespace

EvalSummary evaluateDataset(const fs::path& dataset_dir, const fs::path& out_dir, const EvalConfig& config,
                            bool show_progress, int stop_after) {
  config.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const sim::DatasetIndex index = sim::loadDatasetIndex(dataset_dir);
  require(!index.episodes.empty(), "dataset '{}' lists no episodes", dataset_dir.string());
  fs::create_directories(out_dir);
  checkOrStoreConfig(out_dir, config);
  ResultsStore store(out_dir / "results.jsonl");
  const fs::path scenes_root = sim::datasetScenesRoot(dataset_dir, index, config.scenes_root);

  // Episodes grouped by scene so each scene's world is built once.
  std::map<std::string, std::vector<sim::Episode>> by_scene;
  std::vector<std::string> scene_order;
  EvalSummary summary;
  for (const auto& name : index.episodes) {
    sim::Episode ep = sim::loadDatasetEpisode(dataset_dir, name, scenes_root);
    const std::string scene = ep.scene.describe();
    if (!by_scene.count(scene)) scene_order.push_back(scene);
    for (const auto& key : runKeysFor(ep, config)) {
      ++summary.runs_total;
      summary.runs_skipped += store.contains(key) ? 1 : 0;
    }
    by_scene[scene].push_back(std::move(ep));
  }
  const int todo = summary.runs_total - summary.runs_skipped;
  const bool needs_teach = std::any_of(config.goal_sources.begin(), config.goal_sources.end(),
                                       [](const std::string& s) { return s != "gt-metric"; });
  ProgressBar bar(static_cast<std::size_t>(todo), "eval", show_progress);
  std::atomic<int> done{0}, successes{0}, recorded{0};
  std::atomic<bool> stop{false};
  std::mutex first_error_mutex;
  std::string first_error;

  const int threads = config.threads > 0 ? config.threads : static_cast<int>(std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, threads));
  tbb::parallel_for(std::size_t{0}, scene_order.size(), [&](std::size_t si) {
    const auto& episodes = by_scene.at(scene_order[si]);
    std::shared_ptr<const World> world;
    for (const auto& ep : episodes) {
      std::vector<RunKey> keys;
      for (const auto& key : runKeysFor(ep, config))
        if (!store.contains(key)) keys.push_back(key);
      if (keys.empty() || stop) continue;
      if (!world) world = loadWorld(ep, config.render);
      const std::vector<Observation> teach =
          needs_teach ? sim::loadTeachImages(dataset_dir / ep.id, ep) : std::vector<Observation>{};
      EpisodeRunner runner(*world, ep, teach, config);
      std::optional<RunFigureBase> figure;
      const bool record = recorded.fetch_add(1) < config.record_episodes;
      for (const auto& key : keys) {
        if (stop) return;
        RunTrace trace;
        std::unique_ptr<EpisodeRecorder> recorder;
        if (record) {
          recorder = std::make_unique<EpisodeRecorder>(out_dir / "recordings" / ep.id / runName(key));
          trace.recorder = recorder.get();
        }
        const EpisodeResult r = runner.run(key, &trace);
        if (r.outcome == Outcome::kError) {
          std::lock_guard lock(first_error_mutex);
          if (first_error.empty()) first_error = fmt::format("{}: {}", key.str(), r.error);
        }
        if (recorder) recorder->finish();
        if (config.pictures) {
          if (!figure) figure = makeRunFigureBase(*world, ep);
          writeImageAtomic(out_dir / "pictures" / ep.id / (runName(key) + ".png"), drawRunFigure(*figure, trace, r));
        }
        store.append(r);
        successes += r.success() ? 1 : 0;
        const int n = ++done;
        bar.tick(1, fmt::format("success {:.0f}%", 100.0 * successes / n));
        if (stop_after >= 0 && n >= stop_after) stop = true;
      }
    }
  });
  bar.finish();
  if (!first_error.empty()) spdlog::warn("some runs ended with an error; first: {}", first_error);
  writeReport(out_dir);
  summary.runs_done = done;
  for (const auto& r : store.results()) summary.successes += r.success() ? 1 : 0;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace tango::eval
