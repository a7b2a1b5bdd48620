#pragma once
// Shared by the eval tests: small generated datasets, a short-run config and a
// results.jsonl as comparable lines.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/episode_result.hpp"
#include "eval/eval_config.hpp"
#include "eval/results_store.hpp"
#include "sim/dataset_maker.hpp"
#include "test_util.hpp"

namespace tango::test {

// `houses` houses x 1 episode made with `seed`, once per test process under `name`.
inline std::filesystem::path makeSmallDataset(const std::string& name, int houses, std::uint64_t seed) {
  const std::filesystem::path d = processFixtureDir(name) / "dataset";
  sim::DatasetConfig c;
  c.houses = houses;
  c.episodes_per_house = 1;
  c.seed = seed;
  sim::makeDataset(d, c);
  return d;
}

// A run key by the names results.jsonl uses.
inline eval::RunKey runKey(const std::string& episode, const std::string& controller, const std::string& goal_source,
                           const std::string& difficulty, const std::string& goals, int max_steps) {
  return {episode, parseEnum<nav::ControllerKind>(controller), parseEnum<nav::GoalSourceKind>(goal_source),
          parseEnum<sim::Difficulty>(difficulty), parseEnum<eval::GoalKind>(goals), max_steps};
}

// robohop and tango from easy starts with `goal_sources`, `max_steps` steps, no pictures:
// short runs for tests of bookkeeping, not navigation skill.
inline eval::EvalConfig shortRunConfig(const std::vector<std::string>& goal_sources, int max_steps) {
  eval::EvalConfig c = eval::loadEvalConfig("", {});
  c.controllers = {nav::ControllerKind::kRoboHop, nav::ControllerKind::kTango};
  c.goal_sources = parseEnums<nav::GoalSourceKind>(goal_sources);
  c.difficulties = {sim::Difficulty::kEasy};
  c.max_steps = max_steps;
  c.pictures = false;
  return c;
}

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
