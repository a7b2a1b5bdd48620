// `tango demo` (what `make demo` runs): a small embedded benchmark end to end —
// generate houses and teach runs, run RoboHop and TANGO with gt-metric goals on easy and
// hard starts, print the table, write pictures and one recorded episode.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "core/progress.hpp"
#include "eval/evaluation.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "sim/dataset_maker.hpp"

namespace tango::app {
namespace {

struct DemoOptions {
  std::string out = "demo_out";
  int houses = 6;
  int episodes_per_house = 2;
  std::uint64_t seed = 2025;
  int threads = 0;
};

namespace fs = std::filesystem;

// An earlier demo's eval/ is removed so every run is fresh (results kept from another
// tango version or other options would be resumed silently); dataset/ is replaced by
// makeDataset. Both only when they are what a demo wrote (their markers, output_dir.hpp).
void clearEarlierEval(const fs::path& dir) {
  requireReplaceable(dir, eval::kEvalKind);
  fs::remove_all(dir);
}

void runDemo(const DemoOptions& o) {
  const fs::path out = o.out;
  const fs::path dataset = out / "dataset";
  requireReplaceable(dataset, sim::kDatasetKind);  // before anything is removed
  clearEarlierEval(out / "eval");
  sim::DatasetConfig dc;
  dc.houses = o.houses;
  dc.episodes_per_house = o.episodes_per_house;
  dc.seed = o.seed;
  dc.validate();
  std::printf("[1/2] generating %d houses x %d episodes into %s\n", o.houses, o.episodes_per_house,
              dataset.c_str());
  std::fflush(stdout);  // before the progress bar on stderr
  ProgressBar bar(static_cast<std::size_t>(dc.houses) * dc.episodes_per_house, "dataset");
  sim::makeDataset(dataset, dc, [&] { bar.tick(); });
  eval::EvalConfig config = eval::loadEvalConfig("", {});
  config.controllers = {nav::ControllerKind::kRoboHop, nav::ControllerKind::kTango};
  config.goal_sources = {nav::GoalSourceKind::kGtMetric};
  config.difficulties = {sim::Difficulty::kEasy, sim::Difficulty::kHard};
  config.record_episodes = 1;
  config.threads = o.threads;
  std::printf("[2/2] running robohop and tango (gt-metric goals) on easy and hard starts\n");
  std::fflush(stdout);
  const eval::EvalSummary s = eval::evaluateDataset(dataset, out / "eval", config);
  const auto groups = eval::groupResults(eval::readResults(out / "eval" / "results.jsonl"));
  std::printf("\n%s\n", eval::summaryMarkdown(groups).c_str());
  std::printf("%d runs in %.1f s. Outputs:\n", s.runs_total, s.wall_time_s);
  std::printf("  %s/eval/summary.md, summary.csv   tables\n", out.c_str());
  std::printf("  %s/eval/summary.png               success-rate bars\n", out.c_str());
  std::printf("  %s/eval/pictures/<episode>/      top-down trajectory per run\n", out.c_str());
  std::printf("  %s/eval/recordings/              per-step panels and an MP4 of one episode\n", out.c_str());
  std::printf("  %s/dataset/                      the generated episodes (teach images, poses)\n", out.c_str());
}

const CommandRegistrar kRegistrar("demo", [](CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  auto* demo = app.add_subcommand("demo", "generate a small benchmark and run RoboHop vs TANGO on it");
  demo->add_option("--out", o->out,
                   withDefault("output folder; a rerun replaces the earlier demo's dataset/ and eval/",
                                DemoOptions{}.out));
  demo->add_option("--houses", o->houses, withDefault("houses", DemoOptions{}.houses))->check(CLI::Range(1, 100));
  demo->add_option("--episodes-per-house", o->episodes_per_house,
                   withDefault("episodes per house", DemoOptions{}.episodes_per_house))
      ->check(CLI::Range(1, 10));
  demo->add_option("--seed", o->seed, withDefault("dataset seed", DemoOptions{}.seed));
  demo->add_option("--threads", o->threads, "worker threads (0 = all cores)");
  demo->callback([o] { runDemo(*o); });
});

}  // namespace
}  // namespace tango::app
