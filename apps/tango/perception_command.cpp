// `tango perception check`: perception back-ends against the simulator's ground truth
// on a dataset's teach runs (eval/perception_check.hpp).
#include <opencv2/core/utility.hpp>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "core/progress.hpp"
#include "eval/perception_check.hpp"
#include "sim/dataset.hpp"

namespace tango::app {
namespace {

struct CheckArgs {
  std::string dataset, config_file;
  std::optional<std::string> perception, start_image;  // default: the config's
  std::vector<std::string> overrides;
  eval::PerceptionCheckOptions options;
  bool json = false, quiet = false;
};

void runCheck(const CheckArgs& a) {
  std::vector<std::string> overrides;
  if (a.perception) overrides.push_back("perception_preset=" + *a.perception);
  if (a.start_image) overrides.push_back("start_image=" + *a.start_image);
  overrides.insert(overrides.end(), a.overrides.begin(), a.overrides.end());
  const eval::EvalConfig config = eval::loadEvalConfig(a.config_file, overrides);
  a.options.validate();
  const sim::DatasetIndex index = sim::loadDatasetIndex(a.dataset);
  const std::size_t n = a.options.episodes > 0 ? std::min<std::size_t>(a.options.episodes, index.episodes.size())
                                               : index.episodes.size();
  cv::setNumThreads(1);  // latencies are quoted for one core
  ProgressBar bar(n, "perception check", !a.quiet && !a.json);
  const eval::PerceptionCheckReport report = eval::checkPerception(a.dataset, config, a.options, [&] { bar.tick(); });
  bar.finish();
  if (a.json)
    std::printf("%s\n", eval::perceptionCheckJson(report).dump(2).c_str());
  else
    std::printf("%s", eval::perceptionCheckTable(report).c_str());
}

const CommandRegistrar kRegistrar("perception", [](CLI::App& app) {
  auto* group = app.add_subcommand("perception", "measure perception back-ends against simulator ground truth");
  group->require_subcommand(1);
  auto a = std::make_shared<CheckArgs>();
  auto* c = group->add_subcommand(
      "check", "segment association precision/recall, traversability IoU, localisation accuracy, latencies");
  c->add_option("--dataset", a->dataset, "dataset folder (tango dataset make)")->required();
  c->add_option("--episodes", a->options.episodes, "first N episodes (default all)")->check(CLI::NonNegativeNumber);
  const eval::EvalConfig defaults;
  c->add_option("--perception", a->perception,
                withDefault(withChoices<perception::Backend>("perception preset"), defaults.perception_preset))
      ->check(enumCheck<perception::Backend>());
  c->add_option("--robot-stride", a->options.robot_stride,
                withDefault("robot views at every n-th teach pose", eval::PerceptionCheckOptions{}.robot_stride))
      ->check(CLI::PositiveNumber);
  c->add_option("--views-per-pose", a->options.views_per_pose,
                withDefault("robot views per teach pose, interpolated along the run",
                             eval::PerceptionCheckOptions{}.views_per_pose))
      ->check(CLI::PositiveNumber);
  c->add_option("--tolerance", a->options.localization_tolerance,
                withDefault("localisation counts as correct within this many teach images",
                             eval::PerceptionCheckOptions{}.localization_tolerance))
      ->check(CLI::NonNegativeNumber);
  c->add_option("--start-image", a->start_image,
                withDefault(withChoices<eval::StartImage>("localiser start") + " (known: image 0)",
                            defaults.start_image))
      ->check(enumCheck<eval::StartImage>());
  c->add_option("--config", a->config_file, "YAML config (e.g. configs/tango.yaml)");
  c->add_option("--set", a->overrides, "override a setting: key=value (e.g. perception.classical.matcher.ratio=0.7)");
  c->add_flag("--json", a->json, "print JSON instead of the table");
  c->add_flag("-q,--quiet", a->quiet, "no progress bar");
  c->callback([a] { runCheck(*a); });
});

}  // namespace
}  // namespace tango::app
