#pragma once
// Splitting an evaluation into N shards (`tango eval --shard I/N`, one Slurm array task
// each): every scene goes to exactly one shard, so each world is built once per shard,
// and the split depends only on the scenes and their run counts — never on thread
// counts, on what earlier runs finished or on which machine runs a shard — so every task
// of an array agrees on it without talking to the others.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace tango::eval {

struct Shard {
  int index = 0;  // 0..count-1 (Slurm's SLURM_ARRAY_TASK_ID with --array=0-<N-1>)
  int count = 1;  // 1 = the whole evaluation

  std::string str() const;  // "I/N"
  bool operator==(const Shard&) const = default;
};

// "I/N" with 0 <= I < N, N >= 1; tango::Error naming the text otherwise.
Shard parseShard(const std::string& text);

// The scenes of `shard`, given the number of runs of every scene. Longest-processing-time
// greedy: scenes by run count (most first, then by name) each go to the shard with the
// fewest runs so far (lowest index on ties), which keeps shards within one scene's runs
// of each other. A shard gets no scene when there are fewer scenes than shards.
std::set<std::string> scenesOfShard(const std::map<std::string, int>& runs_per_scene, const Shard& shard);

// OUT/shard.json of a shard's results folder: which shard it holds and how many runs
// that shard has in all (merge refuses shards that are missing runs).
struct ShardFile {
  Shard shard;
  int runs = 0;
};
inline constexpr const char* kShardFile = "shard.json";

// Writes out_dir/shard.json, or checks it when present: resuming a folder as another
// shard (or with a selection of a different size) is a tango::Error.
void checkOrStoreShardFile(const std::filesystem::path& out_dir, const Shard& shard, int runs);
// nullopt when dir holds no shard.json (an unsharded evaluation); tango::Error on a
// damaged one.
std::optional<ShardFile> readShardFile(const std::filesystem::path& dir);

}  // namespace tango::eval
