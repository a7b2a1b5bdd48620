#include "eval/results_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "results_test_util.hpp"
#include "eval/report.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

EpisodeResult makeResult(const std::string& episode, const std::string& controller, const std::string& difficulty,
                         bool success, double spl_value) {
  EpisodeResult r;
  r.key = test::runKey(episode, controller, "gt-metric", difficulty, "teach", 500);
  r.outcome = success ? Outcome::kSuccess : Outcome::kExceededSteps;
  r.steps = success ? 120 : 500;
  r.start_geodesic_m = 3.0;
  r.final_geodesic_m = success ? 0.9 : 2.5;
  r.path_length_m = 4.0;
  r.spl = spl_value;
  return r;
}

TEST(ResultsStore, ResumesWithoutLossOrDuplicates) {
  const auto dir = test::tempDir("store");
  {
    ResultsStore store(dir / "results.jsonl");
    store.append(makeResult("a", "tango", "easy", true, 0.75));
    store.append(makeResult("b", "tango", "easy", false, 0.0));
    EXPECT_THROW(store.append(makeResult("a", "tango", "easy", true, 0.75)), Error);
  }
  ResultsStore again(dir / "results.jsonl");
  EXPECT_TRUE(again.contains(makeResult("a", "tango", "easy", true, 0).key));
  EXPECT_FALSE(again.contains(makeResult("a", "robohop", "easy", true, 0).key));
  again.append(makeResult("c", "tango", "easy", true, 1.0));
  const auto all = readResults(dir / "results.jsonl");
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].key.episode_id, "a");
  EXPECT_DOUBLE_EQ(all[0].spl, 0.75);
  EXPECT_EQ(all[2].key.episode_id, "c");
}

// Before: `eval report` counted a run that appears twice (two evals on one folder) twice,
// while resuming refused the folder; both read through one parser now and refuse it.
TEST(ResultsStore, ReportAndResumeBothRefuseARunListedTwice) {
  const auto dir = test::tempDir("dup");
  {
    ResultsStore store(dir / "results.jsonl");
    store.append(makeResult("a", "tango", "easy", true, 0.75));
    store.append(makeResult("b", "tango", "easy", true, 0.5));
  }
  const std::string text = test::readBytes(dir / "results.jsonl");
  test::writeBytes(dir / "results.jsonl", text + text.substr(0, text.find('\n') + 1));
  for (const auto& attempt : std::vector<std::function<void()>>{[&] { readResults(dir / "results.jsonl"); },
                                                                 [&] { ResultsStore again(dir / "results.jsonl"); },
                                                                 [&] { writeReport(dir); }}) {
    try {
      attempt();
      ADD_FAILURE() << "a duplicated run was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("results.jsonl:3: run 'a|tango"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("already on line 1"), std::string::npos) << e.what();
    }
  }
}

TEST(ResultsStore, DropsTornLastLineOnly) {
  const auto dir = test::tempDir("torn");
  {
    ResultsStore store(dir / "results.jsonl");
    store.append(makeResult("a", "tango", "easy", true, 0.5));
  }
  // Simulate a process killed mid-write of the second line.
  std::string bytes = test::readBytes(dir / "results.jsonl");
  test::writeBytes(dir / "results.jsonl", bytes + bytes.substr(0, 25));
  ResultsStore store(dir / "results.jsonl");
  EXPECT_EQ(store.results().size(), 1u);
  store.append(makeResult("b", "tango", "easy", true, 0.5));
  EXPECT_EQ(readResults(dir / "results.jsonl").size(), 2u);

  // A damaged line in the middle is an error, not silently skipped.
  test::writeBytes(dir / "bad.jsonl", bytes + "{not json}\n" + bytes);
  EXPECT_THROW(ResultsStore(dir / "bad.jsonl"), Error);
  test::writeBytes(dir / "missing.jsonl", "{\"episode\": \"a\"}\n");
  EXPECT_THROW(readResults(dir / "missing.jsonl"), Error);
}

TEST(Report, TableOneCountsAndPercentages) {
  std::vector<EpisodeResult> rs{makeResult("a", "tango", "hard", true, 0.8), makeResult("b", "tango", "hard", false, 0),
                                makeResult("c", "tango", "hard", true, 0.6), makeResult("a", "robohop", "hard", false, 0)};
  const auto groups = groupResults(rs);
  ASSERT_EQ(groups.size(), 2u);
  // robohop sorts before tango, as in the paper's table.
  EXPECT_EQ(groups[0].controller, nav::ControllerKind::kRoboHop);
  EXPECT_EQ(groups[1].episodes, 3);
  EXPECT_EQ(groups[1].successes, 2);
  EXPECT_NEAR(groups[1].success_pct, 66.667, 1e-3);
  EXPECT_NEAR(groups[1].mean_spl, (0.8 + 0.6) / 3, 1e-12);
  // 2 of 3: Wilson 95 % interval [0.2077, 0.9385] (wilson_interval_test.cpp has the formula).
  EXPECT_NEAR(groups[1].success_ci.low, 0.2077, 1e-4);
  EXPECT_NEAR(groups[1].success_ci.high, 0.9385, 1e-4);
  // soft-SPL: start 3 m, path 4 m, final 0.9 m (success) or 2.5 m: (1 - d/3) · 3/4 each,
  // (0.525 + 0.125 + 0.525) / 3 = 0.3917.
  EXPECT_NEAR(groups[1].mean_soft_spl, (0.525 + 0.125 + 0.525) / 3, 1e-12);
  const std::string md = summaryMarkdown(groups);
  EXPECT_NE(md.find("| gt-metric / tango | 66.7 [21–94] (2/3), SPL 0.47, soft 0.39 |"), std::string::npos) << md;
  EXPECT_NE(summaryCsv(groups).find("tango,gt-metric,hard,teach,500,3,2,0,0.6667,0.2077,0.9385,0.4667,0.3917"),
            std::string::npos)
      << summaryCsv(groups);
}

TEST(Report, LocalizedShareOnlyForNoGtGroups) {
  std::vector<EpisodeResult> rs{makeResult("a", "tango", "hard", true, 0.8), makeResult("b", "tango", "hard", true, 0.8)};
  for (auto& r : rs) {
    r.key.goal_source = nav::GoalSourceKind::kTopological;
    r.localized_fraction = r.key.episode_id == "a" ? 0.5 : 0.75;
  }
  rs.push_back(makeResult("a", "tango", "hard", true, 0.8));  // gt-metric: no estimate to score
  const auto groups = groupResults(rs);
  ASSERT_EQ(groups.size(), 2u);
  const std::string csv = summaryCsv(groups), md = summaryMarkdown(groups);
  EXPECT_NE(csv.find("tango,no-gt,hard,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.6250\n"), std::string::npos) << csv;  // the mean of 0.5 and 0.75
  EXPECT_NE(csv.find(",\n"), std::string::npos) << csv;        // gt-metric's column is empty
  EXPECT_NE(md.find("| 62.5 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| – | 0 |"), std::string::npos) << md;
}

TEST(Report, WritesFilesFromResults) {
  const auto dir = test::tempDir("report");
  EXPECT_THROW(writeReport(dir), Error);
  {
    ResultsStore store(dir / "results.jsonl");
    store.append(makeResult("a", "tango", "easy", true, 0.9));
    auto r = makeResult("a", "tango-noswitch", "hard", false, 0);
    r.key.max_steps = 250;
    store.append(r);
  }
  writeReport(dir);
  for (const char* f : {"summary.md", "summary.csv", "summary.png"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_NE(test::readBytes(dir / "summary.md").find("Table III"), std::string::npos);
}

}  // namespace
}  // namespace tango::eval
