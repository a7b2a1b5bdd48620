#include "eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/results_store.hpp"
#include "eval/trajectory_csv.hpp"
#include "sim/dataset_maker.hpp"
#include "results_test_util.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

// One small dataset for the whole suite: 2 houses x 1 episode.
const fs::path& dataset() {
  static const fs::path dir = test::makeSmallDataset("eval_dataset", 2, 11);
  return dir;
}

EvalConfig smallConfig() { return test::shortRunConfig({"gt-metric", "gt-topological"}, 60); }

std::vector<std::string> comparable(const fs::path& out) { return test::comparableResults(out / "results.jsonl"); }

TEST(Evaluation, SameResultsWithOneAndTwoThreads) {
  const auto dir = test::tempDir("threads");
  EvalConfig one = smallConfig();
  one.threads = 1;
  EvalConfig two = smallConfig();
  two.threads = 2;
  const EvalSummary s1 = evaluateDataset(dataset(), dir / "one", one, false);
  evaluateDataset(dataset(), dir / "two", two, false);
  EXPECT_EQ(s1.runs_total, 2 * 2 * 2);  // episodes x controllers x goal sources (one difficulty)
  EXPECT_EQ(comparable(dir / "one"), comparable(dir / "two"));
  for (const char* f : {"summary.md", "summary.csv", "summary.png", "config.yaml"})
    EXPECT_TRUE(fs::exists(dir / "one" / f)) << f;
}

TEST(Evaluation, ResumeAfterInterruptionMatchesUninterrupted) {
  const auto dir = test::tempDir("resume");
  const EvalConfig c = smallConfig();
  evaluateDataset(dataset(), dir / "full", c, false);
  const EvalSummary first = evaluateDataset(dataset(), dir / "cut", c, false, /*stop_after=*/3);
  EXPECT_GE(first.runs_done, 3);
  EXPECT_LT(first.runs_done, first.runs_total);
  const EvalSummary second = evaluateDataset(dataset(), dir / "cut", c, false);
  EXPECT_EQ(second.runs_skipped, first.runs_done);
  EXPECT_EQ(second.runs_done, second.runs_total - first.runs_done);
  EXPECT_EQ(comparable(dir / "cut"), comparable(dir / "full"));
  // A third call finds nothing to do.
  EXPECT_EQ(evaluateDataset(dataset(), dir / "cut", c, false).runs_done, 0);
}

TEST(Evaluation, RefusesToMixConfigurations) {
  const auto dir = test::tempDir("mix");
  EvalConfig c = smallConfig();
  c.controllers = {"robohop"};
  c.goal_sources = {"gt-metric"};
  evaluateDataset(dataset(), dir, c, false);
  c.success_distance_m = 0.5;
  EXPECT_THROW(evaluateDataset(dataset(), dir, c, false), Error);
}

TEST(Evaluation, MalformedDatasetsAndConfigsAreErrors) {
  const auto dir = test::tempDir("bad");
  EXPECT_THROW(evaluateDataset(dir / "missing", dir / "out", smallConfig(), false), Error);
  fs::create_directories(dir / "broken");
  test::writeBytes(dir / "broken" / "dataset.json", "{\"format\": \"tango-dataset\", \"version\": 1");
  EXPECT_THROW(evaluateDataset(dir / "broken", dir / "out2", smallConfig(), false), Error);
  EXPECT_THROW(loadEvalConfig("", {"controllers=[pixnav]"}), Error);
  EXPECT_THROW(loadEvalConfig("", {"max_steps=0"}), Error);
  EXPECT_THROW(loadEvalConfig("", {"tango.kp=fast"}), Error);
  EXPECT_THROW(loadEvalConfig("", {"no_such_key=1"}), Error);
  test::writeBytes(dir / "bad.yaml", "goal_sources: [gt-metric\n");
  EXPECT_THROW(loadEvalConfig((dir / "bad.yaml").string(), {}), Error);
}


TEST(Evaluation, RecordsFailuresAndChosenEpisodes) {
  const auto dir = test::tempDir("record");
  EvalConfig c = test::shortRunConfig({"gt-metric"}, 40);
  c.record_failures = true;
  evaluateDataset(dataset(), dir / "failures", c, false);
  int failed = 0;
  for (const auto& r : readResults(dir / "failures/results.jsonl")) {
    const fs::path rec = dir / "failures/recordings" / r.key.episode_id /
                         fmt::format("{}_{}_{}_{}_{}", r.key.controller, r.key.goal_source, r.key.difficulty,
                                     r.key.goals, r.key.max_steps);
    EXPECT_EQ(fs::exists(rec / "episode.mp4"), !r.success()) << rec;
    if (!r.success()) {
      EXPECT_TRUE(fs::exists(rec / "frames/0000.png")) << rec;
    }
    failed += r.success() ? 0 : 1;
  }
  EXPECT_GT(failed, 0);  // 40 steps are too few for some of these runs: the test records something

  EvalConfig ids = test::shortRunConfig({"gt-metric"}, 20);
  const auto results = readResults(dir / "failures/results.jsonl");
  ids.record_ids = {results.front().key.episode_id};
  evaluateDataset(dataset(), dir / "ids", ids, false);
  std::size_t recorded = 0;
  for (const auto& e : fs::directory_iterator(dir / "ids/recordings")) {
    EXPECT_EQ(e.path().filename(), ids.record_ids[0]);
    recorded += static_cast<std::size_t>(std::distance(fs::directory_iterator(e.path()), fs::directory_iterator()));
  }
  EXPECT_EQ(recorded, 2u);  // both controllers' runs of that episode
  ids.record_ids = {"not-an-episode"};
  EXPECT_THROW(evaluateDataset(dataset(), dir / "bad", ids, false), Error);
}


TEST(Evaluation, TrajectoriesFollowTheRun) {
  const auto dir = test::tempDir("trajectories");
  EvalConfig c = test::shortRunConfig({"gt-metric"}, 30);
  c.controllers = {"tango"};
  c.trajectories = true;
  evaluateDataset(dataset(), dir / "ev", c, false);
  const auto results = readResults(dir / "ev/results.jsonl");
  ASSERT_FALSE(results.empty());
  for (const auto& r : results) {
    const fs::path csv = dir / "ev/trajectories" / r.key.episode_id / "tango_gt-metric_easy_teach_30.csv";
    const std::string text = test::readBytes(csv);
    ASSERT_EQ(text.rfind(kTrajectoryCsvHeader, 0), 0u) << csv;
    // Header, one row per step, the final pose.
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), r.steps + 2) << csv;
    int collided = 0;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    for (int i = 0; i < r.steps && std::getline(in, line); ++i) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
      ASSERT_GE(cells.size(), 9u) << line;
      EXPECT_EQ(cells[0], std::to_string(i));
      collided += cells[7] == "1" ? 1 : 0;
      EXPECT_TRUE(cells[8] == "tango" || cells[8] == "robohop") << line;
    }
    EXPECT_EQ(collided, r.collisions) << csv;  // the CSV's collided column is the count's source
  }
}

}  // namespace
}  // namespace tango::eval
