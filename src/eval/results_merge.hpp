#pragma once
// `tango eval merge DIR... --out DIR`: one results folder from the folders of one
// evaluation's shards (or of any disjoint selections of it), so that the merged folder
// holds what a single process would have written, run for run, and its report is the
// full evaluation's.
#include <filesystem>
#include <string>
#include <vector>

#include "eval/episode_result.hpp"

namespace tango::eval {

struct MergeSummary {
  int folders = 0;
  int runs = 0;
};

// Reads DIR/results.jsonl (+ config.yaml, + shard.json when sharded) of every folder and
// writes out_dir/{config.yaml,results.jsonl} (runs sorted by key), copies the pictures and
// recordings, and writes the report. tango::Error, before anything is written, when:
// a folder is not a results folder; shards are mixed with unsharded folders, of
// different shard counts, missing, given twice or incomplete (fewer runs than the shard
// has: resume it first); results differ in provenance (version, commit, config,
// dataset); a run appears in two folders; out_dir is an input or already holds results.
MergeSummary mergeResults(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir);

}  // namespace tango::eval
