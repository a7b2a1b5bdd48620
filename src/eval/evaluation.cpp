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
#include "core/file_lock.hpp"
#include "core/output_dir.hpp"
#include "core/progress.hpp"
#include "eval/episode_runner.hpp"
#include "eval/error_retry.hpp"
#include "eval/provenance_check.hpp"
#include "eval/record_selection.hpp"
#include "eval/recorder.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "eval/run_figure.hpp"
#include "eval/setup_check.hpp"
#include "sim/dataset.hpp"

namespace fs = std::filesystem;

namespace tango::eval {

std::vector<RunKey> runKeysFor(const sim::Episode& episode, const EvalConfig& config) {
  std::vector<RunKey> keys;
  for (const GoalKind goals : config.goals) {
    if (goals == GoalKind::kAlt && !episode.alt_goal) continue;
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
  return fmt::format("{}_{}", k.modes("_"), k.max_steps);
}

// The config is part of the results' identity: a resumed run must use the same one.
void checkOrStoreConfig(const fs::path& out_dir, EvalConfig config) {
  const fs::path path = out_dir / "config.yaml";
  const std::string yaml = configToYaml(config);
  if (fs::exists(path)) {
    EvalConfig stored;
    stored.perception = perception::perceptionPreset(config.perception_preset);
    loadYamlFile(stored, path.string());
    // Threads, pictures, where the scenes are and the run-key lists do not change results.
    require(resultConfigHash(stored) == resultConfigHash(config),
            "'{}' holds results of a different configuration (see {}): use another --out folder", out_dir.string(),
            path.string());
    return;
  }
  writeFileAtomic(path, yaml);
}

}  // namespace

EvalSummary evaluateDataset(const fs::path& dataset_dir, const fs::path& out_dir, const EvalConfig& config,
                            bool show_progress, int stop_after, const RunSelection& selection) {
  config.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const sim::DatasetIndex index = sim::loadDatasetIndex(dataset_dir);
  require(!index.episodes.empty(), "dataset '{}' lists no episodes", dataset_dir.string());
  checkEvalSetup(config, dataset_dir, index, selection);  // before anything is written
  claimOutputDir(out_dir, kEvalKind);
  // One writer per folder: a second eval on the same --out would write every run twice.
  const FileLock lock(out_dir / kEvalLockFile, fmt::format("results folder '{}'", out_dir.string()));
  removeStaleTemporariesBelow(out_dir);  // what earlier evaluations killed mid-write left
  checkOrStoreConfig(out_dir, config);
  const int retried = dropErrorRuns(out_dir / "results.jsonl");
  ResultsStore store(out_dir / "results.jsonl");
  const Provenance provenance = evalProvenance(config, dataset_dir);
  requireResumable(store.results(), provenance, out_dir);
  const fs::path scenes_root = sim::datasetScenesRoot(dataset_dir, index, config.scenes_root);

  // Episodes grouped by scene so each scene's world is built once; a shard takes whole scenes.
  selection.requireKnown(index.episodes);
  SceneGroups groups;
  std::map<std::string, int> episode_rank;  // place in the dataset, by episode id
  for (std::size_t i = 0; i < index.episodes.size(); ++i) {
    if (!selection.wants(index.episodes[i])) continue;
    sim::Episode ep = sim::loadDatasetEpisode(dataset_dir, index.episodes[i], scenes_root);
    episode_rank.emplace(ep.id, static_cast<int>(i));
    groups.add(std::move(ep));
  }
  groups.keepShard(selection.shard, [&](const sim::Episode& ep) { return runKeysFor(ep, config).size(); });
  const std::vector<std::string>& scene_order = groups.order;
  const auto& by_scene = groups.episodes;
  EvalSummary summary;
  summary.runs_retried = retried;
  for (const auto& scene : scene_order)
    for (const auto& ep : by_scene.at(scene))
      for (const auto& key : runKeysFor(ep, config)) {
        ++summary.runs_total;
        summary.runs_skipped += store.contains(key) ? 1 : 0;
      }
  if (selection.shard.count > 1) checkOrStoreShardFile(out_dir, selection.shard, summary.runs_total);
  const int todo = summary.runs_total - summary.runs_skipped;
  ProgressBar bar(static_cast<std::size_t>(todo), "eval", show_progress);
  std::atomic<int> done{0}, successes{0};
  // Recorded: the dataset's first record_episodes episodes (by their place in the dataset,
  // so a resumed or sharded evaluation records the same ones), record_ids, and failures.
  const RecordSelection recording = recordSelectionOf(config);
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
      // Loaded (and so validated) for every goal source: gt-metric runs do not use the
      // teach images, but a dataset `tango dataset check` rejects must not evaluate.
      const std::vector<Observation> teach = sim::loadTeachImages(dataset_dir / ep.id, ep);
      EpisodeRunner runner(*world, ep, teach, config);
      std::optional<RunFigureBase> figure;
      const bool record = recording.recordsUpfront(ep.id, episode_rank.at(ep.id));
      const auto recorderFor = [&](const RunKey& key) {
        return std::make_unique<EpisodeRecorder>(pathInside(out_dir / "recordings", fs::path(ep.id) / runName(key)));
      };
      for (const auto& key : keys) {
        if (stop) return;
        RunTrace trace;
        std::unique_ptr<EpisodeRecorder> recorder;
        if (record) {
          recorder = recorderFor(key);
          trace.recorder = recorder.get();
        }
        EpisodeResult r = runner.run(key, &trace);
        r.provenance = provenance;
        r.provenance.backends = backendsFor(config, key.goal_source);
        if (r.outcome == Outcome::kError) {
          std::lock_guard lock(first_error_mutex);
          if (first_error.empty()) first_error = fmt::format("{}: {}", key.str(), r.error);
        }
        if (recorder) recorder->finish();
        if (!recorder && recording.failures && !r.success()) {
          // The same run again with the recorder: runs are deterministic, so it is this run.
          RunTrace again;
          const auto failed = recorderFor(key);
          again.recorder = failed.get();
          const EpisodeResult rerun = runner.run(key, &again);
          if (rerun.steps != r.steps || rerun.outcome != r.outcome)
            spdlog::warn("{}: the recorded rerun differs from the run ({} vs {} steps)", key.str(), rerun.steps,
                         r.steps);
          failed->finish();
        }
        if (config.trajectories)
          writeTrajectoryCsv(pathInside(out_dir / "trajectories", fs::path(ep.id) / (runName(key) + ".csv")), trace.steps, trace.final_pose);
        if (config.pictures) {
          if (!figure) figure = makeRunFigureBase(*world, ep);
          writeImageAtomic(pathInside(out_dir / "pictures", fs::path(ep.id) / (runName(key) + ".png")),
                           drawRunFigure(*figure, trace, r));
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
