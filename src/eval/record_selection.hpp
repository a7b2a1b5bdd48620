#pragma once
// `tango eval --record failures|ID,...|N`: which runs get step panels and an MP4.
//   N            every run of the dataset's first N episodes (config record_episodes)
//   ID,ID,...    every run of these episodes (record_ids)
//   failures     every run (record_failures) that did not succeed: it is run again with the recorder once it
//                has failed (runs are deterministic, so the recording is of that run)
#include <string>
#include <vector>

#include "eval/eval_config.hpp"

namespace tango::eval {

struct RecordSelection {
  int first_episodes = 0;             // N
  std::vector<std::string> episodes;  // ID,...
  bool failures = false;

  // Whether runs of the episode at `rank` (its place in the dataset) are recorded as they run.
  bool recordsUpfront(const std::string& episode_id, int rank) const;
};

// tango::Error on an empty text, a negative N or a repeated id.
RecordSelection parseRecordSelection(const std::string& text);

// The config's record_episodes, record_ids and record_failures as one selection.
RecordSelection recordSelectionOf(const EvalConfig& config);

}  // namespace tango::eval
