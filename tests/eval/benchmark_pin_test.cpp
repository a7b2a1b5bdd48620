// Navigation quality, pinned: a seeded small benchmark (3 houses x 1 episode, easy
// starts, 500 steps) whose success counts per controller and goal source must not move
// unnoticed when the navigation code is refactored or its metrics renamed. The numbers are
// what this benchmark gives (runs are deterministic); each says why it is that number.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "eval/evaluation.hpp"
#include "eval/report.hpp"
#include "results_test_util.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

// Successes, runs and results of one evaluation, per goal-source/controller group.
struct Counts {
  std::map<std::string, int> successes, runs;
  std::map<std::string, EpisodeResult> by_run;  // group/episode
};

Counts countResults(const std::filesystem::path& results) {
  Counts n;
  for (const auto& r : readResults(results)) {
    const std::string group = enumName(r.key.goal_source) + "/" + enumName(r.key.controller);
    n.successes[group] += r.success() ? 1 : 0;
    ++n.runs[group];
    n.by_run[group + "/" + r.key.episode_id] = r;
    EXPECT_NE(r.outcome, Outcome::kError) << r.error;
  }
  return n;
}

TEST(BenchmarkPin, SuccessCountsPerControllerAndGoalSource) {
  const auto dir = test::tempDir("pin");
  EvalConfig c = test::shortRunConfig({"gt-metric", "gt-topological"}, 500);
  c.threads = 2;
  evaluateDataset(test::makeSmallDataset("pin_dataset", 3, 1), dir / "ev", c, false);
  auto [successes, runs, by_run] = countResults(dir / "ev/results.jsonl");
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

// The same houses with no ground truth: classical perception (graph segments, SIFT
// matching, depth-plane traversability), known and unknown start image, with the
// localiser's frame-to-frame tracking (30 steps) and the Navigator's lost recovery
// (turning in place after 10 unmatched steps), both defaults, and, from the unknown start,
// without either (track_steps = after_steps = 0, the reference's behaviour).
TEST(BenchmarkPin, NoGtSuccessCountsPerControllerAndStartImage) {
  const auto dir = test::tempDir("pin_nogt");
  const auto dataset = test::makeSmallDataset("pin_dataset", 3, 1);
  struct Setup {
    StartImage start;
    bool reference;  // no tracking, no recovery
    const char* name;
  };
  for (const Setup& setup : {Setup{StartImage::kKnown, false, "known"}, Setup{StartImage::kUnknown, false, "unknown"},
                             Setup{StartImage::kUnknown, true, "unknown_reference"}}) {
    EvalConfig c = test::shortRunConfig({"no-gt"}, 500);
    c.threads = 2;
    c.start_image = setup.start;
    if (setup.reference) {
      c.lost_recovery.after_steps = 0;
      c.topological.localizer.track_steps = 0;
    }
    const auto out = dir / setup.name;
    evaluateDataset(dataset, out, c, false);
    auto [successes, runs, by_run] = countResults(out / "results.jsonl");
    for (const auto& [group, n] : runs) EXPECT_EQ(n, 3) << group;
    const EpisodeResult& robohop_house2 = by_run.at("no-gt/robohop/house0002_ep00_chair_90");
    const EpisodeResult& tango_house2 = by_run.at("no-gt/tango/house0002_ep00_chair_90");
    // Houses 0 and 1: both controllers reach the goal in every setup, never lost. Their
    // estimates are within ±2 images of the teach pose nearest the robot in 58-85 % of the
    // steps. In house 1's TANGO run at match_weight 0.1 the robot drove 0.2-0.3 m beside
    // the teach path, turned up to 0.5 rad from it, and the estimate was up to 4 images
    // behind, then up to 3 ahead (docs/results.md, "Localisation along the robot's own
    // path").
    for (const auto& [run, r] : by_run) {
      if (run.find("/house0002_") == std::string::npos) {
        EXPECT_TRUE(r.success()) << setup.name << " " << run;
        EXPECT_EQ(r.lost_fraction, 0.0) << setup.name << " " << run;
        if (!setup.reference) {
          EXPECT_GT(r.localized_fraction, 0.5) << setup.name << " " << run;
        }
      }
    }
    if (setup.reference) {
      // The reference: TANGO reaches house 2's chair, lost in 2 of its 67 steps.
      EXPECT_EQ(successes["no-gt/tango"], 3);
      EXPECT_LE(tango_house2.lost_fraction, 0.05);
      // From the unknown start the belief begins from the place search, not peaked at the
      // start image, and without tracking RoboHop drives on lost through 19 of its 98
      // house-2 steps before it reaches the chair. (With the filter's match_weight at 0.1,
      // the default before docs/results.md "Localisation along the robot's own path" chose
      // 0.05, it was lost in 47 % of its steps and ran out of them.)
      EXPECT_EQ(successes["no-gt/robohop"], 3);
      EXPECT_EQ(robohop_house2.outcome, Outcome::kSuccess);
      EXPECT_GT(robohop_house2.lost_fraction, 0.1);
      continue;
    }
    // With tracking, where the map matches nothing tracked costs steer TANGO's house-2 run
    // (37 of its 124 steps tracked, none lost) and it reaches the chair from either start.
    // With match_weight 0.1 it took 299 steps (122 tracked); with that and turning after 5
    // unmatched steps instead of 10 it circled beside the chair for 500 steps
    // (docs/results.md, "Turning after 10 unmatched steps").
    EXPECT_EQ(successes["no-gt/tango"], 3) << setup.name;
    EXPECT_EQ(tango_house2.outcome, Outcome::kSuccess) << setup.name;
    EXPECT_GT(tango_house2.tracked_fraction, 0.25) << setup.name;
    EXPECT_LT(tango_house2.lost_fraction, 0.05) << setup.name;
    // Tracked through a third of it, it is within ±2 images of the nearest teach pose in 23 %.
    EXPECT_GT(tango_house2.localized_fraction, 0.2) << setup.name;
    // RoboHop reaches all three: from the known start its house-2 views always match (59
    // steps, never lost); from the unknown start tracking carries it through 16 of its 120
    // steps and it is lost in 1.
    EXPECT_EQ(successes["no-gt/robohop"], 3) << setup.name;
    EXPECT_LT(robohop_house2.lost_fraction, 0.05) << setup.name;
    if (setup.start == StartImage::kKnown) {
      EXPECT_EQ(robohop_house2.lost_fraction, 0.0);
    }
  }
}

}  // namespace
}  // namespace tango::eval
