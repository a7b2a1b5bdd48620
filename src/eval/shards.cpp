#include "eval/shards.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"

namespace tango::eval {
namespace {

int parseCount(std::string_view part, const std::string& text) {
  int value = -1;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
  require(ec == std::errc() && end == part.data() + part.size() && !part.empty(),
          "--shard '{}': expected I/N with whole numbers, 0 <= I < N (e.g. 0/4)", text);
  return value;
}

}  // namespace

std::string Shard::str() const { return fmt::format("{}/{}", index, count); }

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  require(slash != std::string::npos, "--shard '{}': expected I/N, 0 <= I < N (e.g. 0/4)", text);
  Shard s{parseCount(std::string_view(text).substr(0, slash), text),
          parseCount(std::string_view(text).substr(slash + 1), text)};
  require(s.count >= 1 && s.index >= 0 && s.index < s.count, "--shard '{}': expected 0 <= I < N and N >= 1", text);
  return s;
}

std::set<std::string> scenesOfShard(const std::map<std::string, int>& runs_per_scene, const Shard& shard) {
  require(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count, "shard {}: expected 0 <= I < N",
          shard.str());
  std::vector<std::pair<std::string, int>> scenes(runs_per_scene.begin(), runs_per_scene.end());
  std::stable_sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<long> load(static_cast<std::size_t>(shard.count), 0);
  std::set<std::string> mine;
  for (const auto& [scene, runs] : scenes) {
    const auto lightest = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    load[static_cast<std::size_t>(lightest)] += runs;
    if (lightest == shard.index) mine.insert(scene);
  }
  return mine;
}

std::optional<ShardFile> readShardFile(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kShardFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(readTextFile(path.string()));
    ShardFile f{parseShard(j.at("shard").get<std::string>()), j.at("runs").get<int>()};
    require(f.runs >= 0, "runs = {}: expected >= 0", f.runs);
    return f;
  } catch (const nlohmann::json::exception& e) {
    fail("{}: expected {{\"shard\": \"I/N\", \"runs\": K}}: {}", path.string(), e.what());
  } catch (const Error& e) {
    fail("{}: {}", path.string(), e.what());
  }
}

void checkOrStoreShardFile(const std::filesystem::path& out_dir, const Shard& shard, int runs) {
  if (const auto stored = readShardFile(out_dir)) {
    require(stored->shard == shard && stored->runs == runs,
            "'{}' holds shard {} ({} runs), not shard {} ({} runs): use the folder of that shard or a new one",
            out_dir.string(), stored->shard.str(), stored->runs, shard.str(), runs);
    return;
  }
  writeFileAtomic(out_dir / kShardFile, nlohmann::json{{"shard", shard.str()}, {"runs", runs}}.dump() + "\n");
}

}  // namespace tango::eval
