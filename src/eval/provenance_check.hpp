#pragma once
// Results of one table come from one tango build, one configuration and one dataset:
// merge, report and resume refuse to mix provenance (provenance.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "eval/episode_result.hpp"

namespace tango::eval {

// tango::Error unless every result has the same tango version, git commit, config hash
// and dataset hash as the first; the message names origins[i] of both results.
void requireOneProvenance(const std::vector<EpisodeResult>& results, const std::vector<std::string>& origins);
// The same for the lines of one results.jsonl (`tango eval report`).
void requireOneProvenance(const std::filesystem::path& results_file);
// Resuming `dir`: its stored results must have the provenance `current` gives new runs
// (same build: finish an evaluation with the tango that started it, or use a new folder).
void requireResumable(const std::vector<EpisodeResult>& stored, const Provenance& current,
                      const std::filesystem::path& dir);

}  // namespace tango::eval
