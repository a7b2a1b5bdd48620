#pragma once
// Tables of the paper from results.jsonl: Table I (controller × goal source rows,
// easy/hard/full success % and SPL), Table III (auto-switch vs none, hard, 250 steps),
// Table IV (teach vs alt goals), each with episode counts; summary.csv has every
// group; summary.png draws success % bars per controller and difficulty.
#include <filesystem>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "eval/episode_result.hpp"
#include "eval/wilson_interval.hpp"

namespace tango::eval {

// Aggregate over the runs sharing everything but the episode; means are over all runs of
// the group (errors count as failures with their recorded values).
struct GroupStats {
  nav::ControllerKind controller = nav::ControllerKind::kTango;
  nav::GoalSourceKind goal_source = nav::GoalSourceKind::kGtMetric;
  sim::Difficulty difficulty = sim::Difficulty::kEasy;
  GoalKind goals = GoalKind::kTeach;
  int max_steps = 0;
  int episodes = 0;
  int successes = 0;
  int errors = 0;
  double success_pct = 0;
  Interval success_ci;  // 95 % Wilson interval of the success rate (fractions)
  double mean_spl = 0;
  double mean_soft_spl = 0;
  double mean_num_steps = 0;
  double mean_distance_to_goal = 0;  // m, at the end of the run
  double mean_collisions = 0;
  double mean_fallback_fraction = 0;
  double mean_lost_fraction = 0;
  double mean_tracked_fraction = 0;
  double mean_localized_fraction = 0;  // no-gt groups only (EpisodeResult::localized_fraction)
};

std::vector<GroupStats> groupResults(const std::vector<EpisodeResult>& results);

// The values of get(g) that `groups` holds, each once, in the paper's order (the mode enums
// are declared in it): the rows and columns of the tables and the summary figure.
template <class F>
auto presentValues(const std::vector<GroupStats>& groups, F get) {
  using E = std::decay_t<decltype(get(groups.front()))>;
  std::set<E> present;
  for (const auto& g : groups) present.insert(get(g));
  return std::vector<E>(present.begin(), present.end());
}

// Markdown with the three tables (a table is omitted when no run matches it).
std::string summaryMarkdown(const std::vector<GroupStats>& groups);
std::string summaryCsv(const std::vector<GroupStats>& groups);

// Writes summary.md, summary.csv and summary.png into `dir` (atomically) from
// dir/results.jsonl. tango::Error if there is no results file or its lines differ in
// provenance (requireOneProvenance).
void writeReport(const std::filesystem::path& dir);

}  // namespace tango::eval
