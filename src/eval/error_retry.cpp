#include "eval/error_retry.hpp"

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "eval/results_store.hpp"

namespace tango::eval {

int dropErrorRuns(const std::filesystem::path& results_file) {
  if (!std::filesystem::exists(results_file)) return 0;
  int dropped = 0;
  std::string kept;
  for (const auto& r : readResults(results_file)) {
    if (r.outcome == Outcome::kError) {
      ++dropped;
      continue;
    }
    kept += toJson(r).dump() + "\n";
  }
  if (dropped > 0) writeFileAtomic(results_file, kept);
  return dropped;
}

}  // namespace tango::eval
