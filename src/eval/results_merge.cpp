#include "eval/results_merge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "eval/provenance_check.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "eval/shards.hpp"

namespace fs = std::filesystem;

namespace tango::eval {
namespace {

struct Folder {
  fs::path dir;
  std::optional<ShardFile> shard;
  std::vector<EpisodeResult> results;
};

Folder readFolder(const fs::path& dir) {
  require(fs::is_regular_file(dir / "results.jsonl") && fs::is_regular_file(dir / "config.yaml"),
          "'{}' is not a results folder of tango eval (no results.jsonl or config.yaml)", dir.string());
  return {dir, readShardFile(dir), readResults(dir / "results.jsonl")};
}

// Every shard of one count exactly once, each complete; or no shards at all.
void checkShards(const std::vector<Folder>& folders) {
  const bool sharded = folders.front().shard.has_value();
  std::map<int, fs::path> seen;
  for (const auto& f : folders) {
    require(f.shard.has_value() == sharded, "'{}' is {} but '{}' is {}: merge the shards of one evaluation",
            f.dir.string(), f.shard ? "a shard" : "not a shard", folders.front().dir.string(),
            sharded ? "a shard" : "not");
    if (!sharded) continue;
    const Shard& s = f.shard->shard;
    const Shard& first = folders.front().shard->shard;
    require(s.count == first.count, "'{}' holds shard {} but '{}' holds shard {}: shards of different splits",
            f.dir.string(), s.str(), folders.front().dir.string(), first.str());
    const auto [it, inserted] = seen.emplace(s.index, f.dir);
    require(inserted, "shard {} is given twice: '{}' and '{}'", s.str(), it->second.string(), f.dir.string());
    require(static_cast<int>(f.results.size()) == f.shard->runs,
            "'{}' (shard {}) has {} of its {} runs: resume it (rerun its tango eval command) before merging",
            f.dir.string(), s.str(), f.results.size(), f.shard->runs);
  }
  if (!sharded) return;
  const int count = folders.front().shard->shard.count;
  for (int i = 0; i < count; ++i)
    require(seen.count(i), "shard {}/{} is missing: give the folders of all {} shards", i, count, count);
}

void copyTree(const fs::path& from, const fs::path& to) {
  if (!fs::is_directory(from)) return;
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::skip_existing);
}

}  // namespace

MergeSummary mergeResults(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  require(!dirs.empty(), "merge: expected at least one results folder");
  std::vector<Folder> folders;
  for (const auto& d : dirs) {
    require(fs::weakly_canonical(d) != fs::weakly_canonical(out_dir), "merge: --out '{}' is also an input",
            out_dir.string());
    folders.push_back(readFolder(d));
  }
  checkShards(folders);
  std::vector<EpisodeResult> all;
  std::vector<std::string> origins;
  std::map<std::string, fs::path> folder_of_key;
  for (const auto& f : folders)
    for (const auto& r : f.results) {
      const auto [it, inserted] = folder_of_key.emplace(r.key.str(), f.dir);
      require(inserted, "run '{}' is in both '{}' and '{}': merge folders of disjoint runs", r.key.str(),
              it->second.string(), f.dir.string());
      all.push_back(r);
      origins.push_back(fmt::format("'{}' run '{}'", (f.dir / "results.jsonl").string(), r.key.str()));
    }
  requireOneProvenance(all, origins);
  require(!fs::exists(out_dir / "results.jsonl"), "merge: '{}' already holds results: use a new --out folder",
          out_dir.string());

  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.key.str() < b.key.str(); });
  std::string lines;
  for (const auto& r : all) lines += toJson(r).dump() + "\n";
  fs::create_directories(out_dir);
  writeFileAtomic(out_dir / "config.yaml", readTextFile((folders.front().dir / "config.yaml").string()));
  for (const auto& f : folders)
    for (const char* sub : {"pictures", "recordings", "trajectories"}) copyTree(f.dir / sub, out_dir / sub);
  writeFileAtomic(out_dir / "results.jsonl", lines);  // last: its presence marks a finished merge
  writeReport(out_dir);
  return {static_cast<int>(folders.size()), static_cast<int>(all.size())};
}

}  // namespace tango::eval
