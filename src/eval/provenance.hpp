#pragma once
// Where a result came from, recorded on every line of results.jsonl so that results of
// different builds, configurations or datasets are never mixed up (merge and report
// refuse to combine them): tango's version and git commit, a hash of the resolved
// configuration, a hash of the dataset index and the back-ends that served the run.
#include <filesystem>
#include <string>

#include "eval/eval_config.hpp"

namespace tango::eval {

// The perception back-end of each component, resolved (a dnn back-end with its model
// file): "gt", "classical", "sensor", "geometric" or "dnn:<model path>".
struct Backends {
  std::string segmenter, matcher, depth, traversability;
  bool operator==(const Backends&) const = default;
};

struct Provenance {
  std::string tango_version;  // CMake project version
  std::string git_commit;     // commit the build was configured from ("unknown" outside git)
  std::string config_hash;    // 16 hex digits: resultConfigHash()
  std::string dataset_hash;   // 16 hex digits: FNV-1a of DATASET/dataset.json
  Backends backends;          // of the run's goal source
  bool operator==(const Provenance&) const = default;
};

// The config with every field that does not change a run's result reset to its default:
// threads, pictures, recordings, trajectories, where the scenes are, and the run-key lists (each run's
// key holds its controller, goal source, difficulty, goal kind and step budget). Two
// folders whose configs agree here may be resumed into each other and merged.
EvalConfig resultConfig(EvalConfig config);
// FNV-1a of resultConfig(config) as JSON, 16 hex digits.
std::string resultConfigHash(const EvalConfig& config);

// What served each component for a goal source: gt-metric and gt-topological runs use the
// simulator's ground truth, no-gt runs the configured perception.
Backends backendsFor(const EvalConfig& config, nav::GoalSourceKind goal_source);

// Version, commit and the two hashes (backends left empty: they depend on the run).
// tango::Error if dataset_dir has no dataset.json.
Provenance evalProvenance(const EvalConfig& config, const std::filesystem::path& dataset_dir);

}  // namespace tango::eval
