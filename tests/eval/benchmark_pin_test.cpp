// Navigation quality, pinned: a seeded small benchmark (3 houses x 1 episode, easy
// starts, 500 steps) whose success counts per controller and goal source must not move
// unnoticed when the navigation code is refactored or its metrics renamed. The numbers are
// what this benchmark gives (runs are deterministic); each says why it is that number.
#include <gtest/gtest.h>

#include <map>

#include "eval/evaluation.hpp"
#include "eval/report.hpp"
#include "results_test_util.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

TEST(BenchmarkPin, SuccessCountsPerControllerAndGoalSource) {
  const auto dir = test::tempDir("pin");
  EvalConfig c = test::shortRunConfig({"gt-metric", "gt-topological"}, 500);
  c.threads = 2;
  evaluateDataset(test::makeSmallDataset("pin_dataset", 3, 1), dir / "ev", c, false);
  std::map<std::string, int> successes, runs;
  std::map<std::string, EpisodeResult> by_run;
  for (const auto& r : readResults(dir / "ev/results.jsonl")) {
    const std::string group = enumName(r.key.goal_source) + "/" + enumName(r.key.controller);
    successes[group] += r.success() ? 1 : 0;
    ++runs[group];
    by_run[group + "/" + r.key.episode_id] = r;
    EXPECT_NE(r.outcome, Outcome::kError) << r.error;
  }
  for (const auto& [group, n] : runs) EXPECT_EQ(n, 3) << group;
  // With the simulator's goal costs both controllers reach all three goals from 3 m.
  EXPECT_EQ(successes["gt-metric/robohop"], 3);
  EXPECT_EQ(successes["gt-metric/tango"], 3);
  // With gt segments matched through the teach map, house 2's chair is not reached by
  // either controller: both press against furniture for most of their 500 steps (> 400
  // collisions) and stop 1.3-1.9 m short of the 1 m radius.
  EXPECT_EQ(successes["gt-topological/robohop"], 2);
  EXPECT_EQ(successes["gt-topological/tango"], 2);
  for (const char* controller : {"robohop", "tango"}) {
    const EpisodeResult& r = by_run.at(std::string("gt-topological/") + controller + "/house0002_ep00_chair_90");
    EXPECT_EQ(r.outcome, Outcome::kExceededSteps) << controller;
    EXPECT_GT(r.collisions, 400) << controller;
  }
  // SPL: robohop's gt-metric paths are near-shortest; tango's house-2 run detours (362
  // steps for a 3 m start), which pulls its mean SPL well below robohop's.
  const auto groups = groupResults(readResults(dir / "ev/results.jsonl"));
  double robohop_spl = 0, tango_spl = 0;
  for (const auto& g : groups)
    if (g.goal_source == nav::GoalSourceKind::kGtMetric)
      (g.controller == nav::ControllerKind::kTango ? tango_spl : robohop_spl) = g.mean_spl;
  EXPECT_GT(robohop_spl, 0.95);
  EXPECT_LT(tango_spl, robohop_spl - 0.1);
}

}  // namespace
}  // namespace tango::eval
