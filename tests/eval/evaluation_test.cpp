#include "eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/results_store.hpp"
#include "sim/dataset_maker.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

// One small dataset for the whole suite: 2 houses x 1 episode.
const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path d = test::processFixtureDir("eval_dataset") / "dataset";
    {
      sim::DatasetConfig c;
      c.houses = 2;
      c.episodes_per_house = 1;
      c.seed = 11;
      sim::makeDataset(d, c);
    }
    return d;
  }();
  return dir;
}

EvalConfig smallConfig() {
  EvalConfig c = loadEvalConfig("", {});
  c.controllers = {"robohop", "tango"};
  c.goal_sources = {"gt-metric", "gt-topological"};
  c.difficulties = {"easy"};
  c.max_steps = 60;  // short runs: these tests check bookkeeping, not navigation skill
  c.pictures = false;
  return c;
}

// Results without the wall time, sorted by key: what must not depend on threads or resumes.
std::vector<std::string> comparable(const fs::path& out) {
  std::vector<std::string> lines;
  for (auto r : readResults(out / "results.jsonl")) {
    r.wall_time_s = 0;
    lines.push_back(toJson(r).dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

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

TEST(Evaluation, UnknownStartNoGtRunsRecordIt) {
  const auto dir = test::tempDir("unknown_start");
  EvalConfig c = smallConfig();
  c.controllers = {"tango"};
  c.goal_sources = {"no-gt"};
  c.max_steps = 20;  // bookkeeping: the localiser starts without the teach image and the result says so
  c.start_image = "unknown";
  evaluateDataset(dataset(), dir, c, false);
  const auto results = readResults(dir / "results.jsonl");
  ASSERT_EQ(results.size(), 2u);
  for (const auto& r : results) {
    EXPECT_EQ(r.start_image, "unknown");
    EXPECT_NE(r.outcome, Outcome::kError) << r.error;
  }
  c.start_image = "known";  // another configuration: refused in the same folder
  EXPECT_THROW(evaluateDataset(dataset(), dir, c, false), Error);
  EXPECT_THROW(loadEvalConfig("", {"start_image=maybe"}), Error);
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

}  // namespace
}  // namespace tango::eval
