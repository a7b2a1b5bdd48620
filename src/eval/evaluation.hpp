#pragma once
// `tango eval`: every run of a dataset (episodes × controllers × goal sources ×
// difficulties × goal kinds), in parallel over scenes with TBB, appended to
// OUT/results.jsonl as each finishes (resumable), then the report (report.hpp).
// Results do not depend on the thread count: each run is deterministic on its own.
#include <filesystem>
#include <functional>
#include <vector>

#include "eval/eval_config.hpp"
#include "eval/episode_result.hpp"
#include "eval/run_selection.hpp"
#include "sim/episode.hpp"

namespace tango::eval {

inline constexpr const char* kEvalKind = "tango-eval";        // marker of a results folder
inline constexpr const char* kEvalLockFile = ".tango-lock";   // held while an evaluation runs

struct EvalSummary {
  int runs_total = 0;    // runs the config asks for
  int runs_skipped = 0;  // already in results.jsonl (resumed)
  int runs_retried = 0;  // recorded as errors by an earlier evaluation, so run again
  int runs_done = 0;     // run now
  int successes = 0;     // among all runs in results.jsonl
  double wall_time_s = 0;
};

// The runs of one episode the config asks for (alt-goal runs only where it has one).
std::vector<RunKey> runKeysFor(const sim::Episode& episode, const EvalConfig& config);

// Runs what is missing from out_dir/results.jsonl and writes the report. Setup errors
// (setup_check.hpp) are a tango::Error before anything is written; runs recorded as
// errors are run again (error_retry.hpp). The config is
// stored as out_dir/config.yaml; resuming with a different config is a tango::Error.
// out_dir must be new, empty or a results folder (its marker); it is locked while this
// runs (a second evaluation on it is a tango::Error) and temporaries that killed
// evaluations left in it are removed first. Every episode's teach images are loaded and
// checked, whatever the goal source. The first config.record_episodes episodes of the
// dataset are recorded (the same ones when resumed).
// `stop_after` (tests) stops after that many new runs, as an interruption would.
// `selection` limits the runs to some episodes and/or one shard (run_selection.hpp); a
// shard's folder records it in shard.json (resuming it as another shard is a tango::Error).
EvalSummary evaluateDataset(const std::filesystem::path& dataset_dir, const std::filesystem::path& out_dir,
                            const EvalConfig& config, bool progress = true, int stop_after = -1,
                            const RunSelection& selection = {});

}  // namespace tango::eval
