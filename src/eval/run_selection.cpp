#include "eval/run_selection.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"

namespace tango::eval {
namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

bool RunSelection::wants(const std::string& episode_id) const {
  return episodes.empty() || std::find(episodes.begin(), episodes.end(), episode_id) != episodes.end();
}

void RunSelection::requireKnown(const std::vector<std::string>& dataset_episodes) const {
  for (const auto& id : episodes)
    require(std::find(dataset_episodes.begin(), dataset_episodes.end(), id) != dataset_episodes.end(),
            "--episodes: '{}' is not an episode of the dataset (see its dataset.json)", id);
}

std::vector<std::string> parseEpisodeList(const std::string& text) {
  std::vector<std::string> ids;
  const bool from_file = !text.empty() && text[0] == '@';
  std::istringstream in(from_file ? readTextFile(text.substr(1)) : text);
  for (std::string item; std::getline(in, item, from_file ? '\n' : ',');) {
    item = trimmed(item);
    if (item.empty() || (from_file && item[0] == '#')) continue;
    ids.push_back(item);
  }
  require(!ids.empty(), "--episodes '{}': expected ID,ID,... or @FILE with one id per line", text);
  std::set<std::string> seen;
  for (const auto& id : ids) require(seen.insert(id).second, "--episodes '{}': '{}' is listed twice", text, id);
  return ids;
}

void SceneGroups::add(sim::Episode episode) {
  const std::string scene = episode.scene.describe();
  if (!episodes.count(scene)) order.push_back(scene);
  episodes[scene].push_back(std::move(episode));
}

void SceneGroups::keepScenes(const std::map<std::string, int>& runs_per_scene, const Shard& shard) {
  const std::set<std::string> mine = scenesOfShard(runs_per_scene, shard);
  std::erase_if(order, [&](const std::string& scene) { return !mine.count(scene); });
  std::erase_if(episodes, [&](const auto& entry) { return !mine.count(entry.first); });
}

}  // namespace tango::eval
