#include "eval/provenance.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/version.hpp"

namespace tango::eval {
namespace {

std::string hex16(std::uint64_t h) { return fmt::format("{:016x}", h); }

// A back-end by its name; dnn back-ends with their weights.
template <class B>
std::string backendName(B backend, const std::string& model) {
  return backend == B::kDnn ? "dnn:" + model : enumName(backend);
}

}  // namespace

EvalConfig resultConfig(EvalConfig config) {
  const EvalConfig defaults;
  config.threads = defaults.threads;
  config.scenes_root = defaults.scenes_root;
  config.pictures = defaults.pictures;
  config.record_episodes = defaults.record_episodes;
  config.record_ids = defaults.record_ids;
  config.record_failures = defaults.record_failures;
  config.trajectories = defaults.trajectories;
  config.controllers = defaults.controllers;
  config.goal_sources = defaults.goal_sources;
  config.difficulties = defaults.difficulties;
  config.goals = defaults.goals;
  config.max_steps = defaults.max_steps;
  return config;
}

std::string resultConfigHash(const EvalConfig& config) {
  EvalConfig c = resultConfig(config);
  return hex16(fnv1a64(toJson(fieldsOf(c)).dump()));
}

Backends backendsFor(const EvalConfig& config, nav::GoalSourceKind goal_source) {
  // gt sources: the simulator's ground truth and sensor depth.
  const perception::PerceptionConfig p =
      goal_source == nav::GoalSourceKind::kTopological ? config.perception : perception::PerceptionConfig{};
  // The dnn matcher's weights are SuperPoint's; LightGlue (if any) is part of its config hash.
  return {backendName(p.segmenter, p.dnn.fastsam.model), backendName(p.matcher, p.dnn.superpoint.model),
          backendName(p.depth, p.dnn.depth_anything.model), backendName(p.traversability, p.dnn.clip.model)};
}

Provenance evalProvenance(const EvalConfig& config, const std::filesystem::path& dataset_dir) {
  const std::filesystem::path index = dataset_dir / "dataset.json";
  require(std::filesystem::is_regular_file(index), "'{}' is not a dataset: no dataset.json", dataset_dir.string());
  Provenance p;
  p.tango_version = core::version();
  p.git_commit = core::gitCommit();
  p.config_hash = resultConfigHash(config);
  p.dataset_hash = hex16(fnv1a64(readTextFile(index.string())));
  return p;
}

}  // namespace tango::eval
