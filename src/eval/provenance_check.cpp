#include "eval/provenance_check.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "eval/results_store.hpp"

namespace tango::eval {

void requireOneProvenance(const std::vector<EpisodeResult>& results, const std::vector<std::string>& origins) {
  require(origins.size() == results.size(), "requireOneProvenance: {} origins for {} results", origins.size(),
          results.size());
  if (results.empty()) return;
  const Provenance& a = results.front().provenance;
  for (std::size_t i = 1; i < results.size(); ++i) {
    const Provenance& b = results[i].provenance;
    const auto check = [&](const char* what, const std::string& x, const std::string& y) {
      require(x == y,
              "results of different {}: {} ({}) and {} ({}); one table holds runs of one tango build, "
              "configuration and dataset: rerun the odd ones, or use a new --out folder",
              what, origins.front(), x, origins[i], y);
    };
    check("tango versions", a.tango_version, b.tango_version);
    check("git commits", a.git_commit, b.git_commit);
    check("configurations (config_hash)", a.config_hash, b.config_hash);
    check("datasets (dataset_hash)", a.dataset_hash, b.dataset_hash);
  }
}

void requireOneProvenance(const std::filesystem::path& results_file) {
  const std::vector<EpisodeResult> results = readResults(results_file);
  std::vector<std::string> origins;
  for (const auto& r : results) origins.push_back(fmt::format("'{}' run '{}'", results_file.string(), r.key.str()));
  requireOneProvenance(results, origins);
}

void requireResumable(const std::vector<EpisodeResult>& stored, const Provenance& current,
                      const std::filesystem::path& dir) {
  if (stored.empty()) return;
  EpisodeResult next;
  next.provenance = current;
  std::vector<EpisodeResult> both{stored.front(), next};
  requireOneProvenance(both, {fmt::format("'{}' (its results)", dir.string()), "this evaluation"});
}

}  // namespace tango::eval
