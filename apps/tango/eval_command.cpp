// `tango eval`: run the benchmark and write the paper's tables; `tango eval report DIR`
// regenerates the tables from results.jsonl.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "core/progress.hpp"
#include "eval/evaluation.hpp"
#include "eval/record_selection.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "nav/nav_modes.hpp"
#include "scene_dataset_options.hpp"
#include "sim/dataset_maker.hpp"

namespace tango::app {
namespace {

struct EvalOptions {
  std::string dataset, out, config_file;
  std::optional<int> generate;
  SceneOptions scenes;  // --generate from mesh / HM3D scenes; --scenes-root also finds a dataset's scenes
  int episodes_per_house = sim::DatasetConfig{}.episodes_per_house;
  std::uint64_t seed = sim::DatasetConfig{}.seed;
  std::vector<std::string> controllers, goal_sources, difficulties, goals, overrides;
  std::optional<int> max_steps, threads;
  std::optional<std::string> record;  // failures | ID,... | N
  std::optional<double> success_distance;
  std::optional<std::string> perception, start_image;
  std::string episode_list, shard;  // --episodes ID,...|@file; --shard I/N
  bool no_pictures = false, trajectories = false, quiet = false;
};

void runEval(const EvalOptions& o) {
  const bool generate = o.generate.has_value() || o.scenes.given();
  require(o.dataset.empty() == generate, "give exactly one of --dataset DIR or --generate N / --scenes PATH...");
  std::vector<std::string> overrides;
  if (o.perception) overrides.push_back("perception_preset=" + *o.perception);
  if (o.start_image) overrides.push_back("start_image=" + *o.start_image);
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  eval::EvalConfig config = eval::loadEvalConfig(o.config_file, overrides);
  if (!o.controllers.empty()) config.controllers = parseEnums<nav::ControllerKind>(o.controllers);
  if (!o.goal_sources.empty()) config.goal_sources = parseEnums<nav::GoalSourceKind>(o.goal_sources);
  if (!o.difficulties.empty()) config.difficulties = parseEnums<sim::Difficulty>(o.difficulties);
  if (!o.goals.empty()) config.goals = parseEnums<eval::GoalKind>(o.goals);
  if (o.max_steps) config.max_steps = *o.max_steps;
  if (o.threads) config.threads = *o.threads;
  if (o.record) {
    const eval::RecordSelection r = eval::parseRecordSelection(*o.record);
    config.record_episodes = r.first_episodes;
    config.record_ids = r.episodes;
    config.record_failures = r.failures;
  }
  if (o.trajectories) config.trajectories = true;
  if (o.success_distance) config.success_distance_m = *o.success_distance;
  if (o.no_pictures) config.pictures = false;
  if (!generate) config.scenes_root = o.scenes.scenes_root;
  config.validate();

  std::filesystem::path dataset = o.dataset;
  if (generate) {
    // OUT is the results folder: claimed before OUT/dataset is made inside it.
    claimOutputDir(o.out, eval::kEvalKind);
    dataset = std::filesystem::path(o.out) / "dataset";
    sim::DatasetConfig dc;
    dc.episodes_per_house = o.episodes_per_house;
    dc.seed = o.seed;
    if (!o.scenes.given()) dc.houses = *o.generate;
    else if (o.scenes.episodes_per_scene) dc.episodes_per_house = *o.scenes.episodes_per_scene;
    dc.validate();
    if (isOutputDir(dataset, sim::kDatasetKind)) {
      // resuming: the same dataset or none
      sim::requireDatasetMadeWith(dataset, dc, o.scenes.given() ? "scenes" : "houses");
      if (o.scenes.given()) requireDatasetFromScenes(dataset.string(), o.scenes, o.generate);
    } else if (o.scenes.given()) {
      makeDatasetFromScenes(o.scenes, dc, dataset.string(), o.quiet, o.generate);
    } else {
      ProgressBar bar(static_cast<std::size_t>(dc.houses) * dc.episodes_per_house, "dataset", !o.quiet);
      sim::makeDataset(dataset, dc, [&] { bar.tick(); });
    }
  }
  eval::RunSelection selection;
  if (!o.episode_list.empty()) selection.episodes = eval::parseEpisodeList(o.episode_list);
  if (!o.shard.empty()) selection.shard = eval::parseShard(o.shard);
  const eval::EvalSummary s = eval::evaluateDataset(dataset, o.out, config, !o.quiet, -1, selection);
  std::printf("%d runs (%d resumed from earlier, %d errors retried), %d successful, %.1f s\n", s.runs_total,
              s.runs_skipped, s.runs_retried, s.successes, s.wall_time_s);
  std::printf("%s", eval::summaryMarkdown(eval::groupResults(eval::readResults(std::filesystem::path(o.out) /
                                                                                "results.jsonl")))
                        .c_str());
  std::printf("\nwrote %s/{results.jsonl,summary.md,summary.csv,summary.png,pictures/}\n", o.out.c_str());
}

const CommandRegistrar kRegistrar("eval", [](CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  auto* eval = app.add_subcommand("eval", "run the benchmark: success rate / SPL tables of the paper");
  eval->add_option("--dataset", o->dataset, "dataset folder (tango dataset make)");
  eval->add_option("--generate", o->generate, "generate N houses (or use the first N --scenes) into OUT/dataset instead")
      ->check(CLI::Range(1, 10000));
  o->scenes.add(eval);
  eval->add_option("--episodes-per-house", o->episodes_per_house,
                   withDefault("with --generate", sim::DatasetConfig{}.episodes_per_house));
  eval->add_option("--seed", o->seed, withDefault("with --generate: dataset seed", sim::DatasetConfig{}.seed));
  const eval::EvalConfig defaults;
  addEnumListOption<nav::ControllerKind>(eval, "--controllers", o->controllers, "controllers");
  addEnumListOption<nav::GoalSourceKind>(eval, "--goal-source", o->goal_sources, "goal sources");
  addEnumListOption<sim::Difficulty>(eval, "--difficulty", o->difficulties, "start difficulties");
  addEnumListOption<eval::GoalKind>(eval, "--goals", o->goals, "goal kinds");
  eval->add_option("--max-steps", o->max_steps, withDefault("step budget", defaults.max_steps));
  eval->add_option("--success-distance", o->success_distance,
                   withDefault("success radius, metres", defaults.success_distance_m));
  eval->add_option("--perception", o->perception,
                   withDefault(withChoices<perception::Backend>("no-gt perception preset"), defaults.perception_preset))
      ->check(enumCheck<perception::Backend>());
  eval->add_option("--start-image", o->start_image,
                   withDefault(withChoices<eval::StartImage>("no-gt start teach image"), defaults.start_image))
      ->check(enumCheck<eval::StartImage>());
  eval->add_option("--threads", o->threads, "worker threads (0 = all cores)");
  eval->add_option("--episodes", o->episode_list, "run only these episodes: ID,ID,... or @FILE (one id a line)");
  eval->add_option("--shard", o->shard, "run shard I of N (0 <= I < N; whole scenes; its own --out folder)");
  eval->add_option("--record", o->record,
                   "step panels + MP4 for: N (the first N episodes), ID,ID,... (these episodes) or failures");
  eval->add_flag("--trajectories", o->trajectories, "write each run's per-step CSV to OUT/trajectories/");
  eval->add_option("--config", o->config_file, "YAML config (e.g. configs/tango.yaml)");
  eval->add_option("--set", o->overrides, "override a setting: key=value (e.g. tango.kp=0.3)");
  eval->add_flag("--no-pictures", o->no_pictures, "skip the per-run top-down pictures");
  eval->add_flag("-q,--quiet", o->quiet, "no progress bar");
  eval->add_option("--out", o->out, "results folder (resumes if it holds earlier results)");

  auto report_dir = std::make_shared<std::string>();
  auto* report = eval->add_subcommand("report", "regenerate summary.md/csv/png from DIR/results.jsonl");
  report->add_option("dir", *report_dir, "results folder")->required();
  report->callback([report_dir] {
    eval::writeReport(*report_dir);
    std::printf("%s", eval::summaryMarkdown(eval::groupResults(
                          eval::readResults(std::filesystem::path(*report_dir) / "results.jsonl"))).c_str());
  });
  eval->callback([o, eval] {
    if (!eval->get_subcommands().empty()) return;  // report, merge
    require(!o->out.empty(), "--out DIR is required");
    runEval(*o);
  });
});

}  // namespace
}  // namespace tango::app
