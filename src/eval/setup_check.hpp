#pragma once
// What would make every run of an evaluation end as an error, checked before the first
// run so that `tango eval` fails at once with a non-zero exit (and writes nothing into
// its results folder) instead of recording hundreds of "error" rows: every selected
// episode loads (a bad dataset), every mesh / HM3D scene file is a readable file, and the
// no-gt perception back-ends can be built (missing or unreadable ONNX models, text
// embeddings). Problems of single runs (a goal not in a map, say) stay per-run errors.
#include <filesystem>

#include "eval/eval_config.hpp"
#include "eval/run_selection.hpp"
#include "sim/dataset.hpp"

namespace tango::eval {

// tango::Error naming the episode, file or back-end and what was expected.
void checkEvalSetup(const EvalConfig& config, const std::filesystem::path& dataset_dir,
                    const sim::DatasetIndex& index, const RunSelection& selection);

}  // namespace tango::eval
