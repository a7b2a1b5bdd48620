#pragma once
// Shared by the eval tests: a results.jsonl as comparable lines.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/results_store.hpp"

namespace tango::test {

// The lines of `file` without the wall time, sorted: what must not depend on threads,
// resumes, shards or retries.
inline std::vector<std::string> comparableResults(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  for (auto r : eval::readResults(file)) {
    r.wall_time_s = 0;
    lines.push_back(toJson(r).dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

}  // namespace tango::test
