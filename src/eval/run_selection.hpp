#pragma once
// Which runs of an evaluation this process does: `--episodes ID,...|@file` (a subset of
// the dataset's episodes) and `--shard I/N` (shards.hpp). Neither changes a run's key or
// result, so a selection's results merge with the others' into the full evaluation.
#include <map>
#include <string>
#include <vector>

#include "eval/shards.hpp"
#include "sim/episode.hpp"

namespace tango::eval {

struct RunSelection {
  std::vector<std::string> episodes;  // episode ids (their dataset folder names); empty = all
  Shard shard;                        // 0/1 = the whole evaluation

  bool wants(const std::string& episode_id) const;
  // tango::Error naming the first id of `episodes` that `dataset_episodes` lacks.
  void requireKnown(const std::vector<std::string>& dataset_episodes) const;
};

// "ID,ID,..." or "@FILE" (one id per line; blank lines and lines starting with # skipped).
// tango::Error on an empty list, an unreadable file or a repeated id.
std::vector<std::string> parseEpisodeList(const std::string& text);

// Episodes grouped by scene, scenes in first-seen order: the unit shards split.
struct SceneGroups {
  std::vector<std::string> order;
  std::map<std::string, std::vector<sim::Episode>> episodes;

  void add(sim::Episode episode);
  // Drops the scenes that are not the shard's; `runs_of(episode)` counts an episode's runs.
  template <class RunsOf>
  void keepShard(const Shard& shard, RunsOf&& runs_of);

 private:
  void keepScenes(const std::map<std::string, int>& runs_per_scene, const Shard& shard);
};

template <class RunsOf>
void SceneGroups::keepShard(const Shard& shard, RunsOf&& runs_of) {
  std::map<std::string, int> runs;
  for (const auto& [scene, eps] : episodes)
    for (const auto& ep : eps) runs[scene] += static_cast<int>(runs_of(ep));
  keepScenes(runs, shard);
}

}  // namespace tango::eval
