#include "eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <sstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/file_lock.hpp"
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
  c.controllers = {nav::ControllerKind::kRoboHop};
  c.goal_sources = {nav::GoalSourceKind::kGtMetric};
  evaluateDataset(dataset(), dir, c, false);
  c.success_distance_m = 0.5;
  EXPECT_THROW(evaluateDataset(dataset(), dir, c, false), Error);
}

using test::errorOf;

EvalConfig tinyConfig() {
  EvalConfig c = smallConfig();
  c.controllers = {nav::ControllerKind::kRoboHop};
  c.goal_sources = {nav::GoalSourceKind::kGtMetric};
  c.max_steps = 5;
  c.threads = 1;
  return c;
}

// Before: two evals on one --out wrote every run twice (no lock).
TEST(Evaluation, OneEvaluationPerResultsFolder) {
  const auto dir = test::tempDir("lock");
  evaluateDataset(dataset(), dir / "out", tinyConfig(), false);
  const FileLock held(dir / "out" / kEvalLockFile, "test");  // as a running evaluation holds it
  EXPECT_NE(errorOf([&] { evaluateDataset(dataset(), dir / "out", tinyConfig(), false); }).find("in use by another"),
            std::string::npos);
}

// Before: --out on a folder of the user's was written into; on a file it was an internal error.
TEST(Evaluation, RefusesOutputFoldersItDidNotWrite) {
  const auto dir = test::tempDir("foreign");
  fs::create_directories(dir / "mine");
  test::writeBytes(dir / "mine" / "notes.txt", "mine");
  test::writeBytes(dir / "file", "mine");
  EXPECT_THROW(evaluateDataset(dataset(), dir / "mine", tinyConfig(), false), Error);
  EXPECT_THROW(evaluateDataset(dataset(), dir / "file", tinyConfig(), false), Error);
  EXPECT_EQ(test::readBytes(dir / "file"), "mine");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "mine"), fs::directory_iterator()), 1);
}

// Before: gt-metric runs never read the teach images, so a dataset `tango dataset check`
// rejects evaluated with exit 0.
TEST(Evaluation, TeachImagesAreCheckedForEveryGoalSource) {
  const auto dir = test::tempDir("teach");
  fs::copy(dataset(), dir / "ds", fs::copy_options::recursive);
  const sim::DatasetIndex index = sim::loadDatasetIndex(dir / "ds");
  fs::remove(dir / "ds" / index.episodes[0] / "depth" / "00002.png");
  EXPECT_NE(errorOf([&] { evaluateDataset(dir / "ds", dir / "out", tinyConfig(), false); }).find("depth/ has"),
            std::string::npos);
}

// Before: the first episodes *this process* reached were recorded, so a resumed
// evaluation recorded other episodes than an uninterrupted one.
TEST(Evaluation, ResumedEvaluationRecordsTheSameEpisodes) {
  const auto dir = test::tempDir("record");
  EvalConfig c = tinyConfig();
  c.record_episodes = 1;
  c.difficulties = {sim::Difficulty::kEasy, sim::Difficulty::kHard};  // two runs per episode
  evaluateDataset(dataset(), dir / "full", c, false);
  evaluateDataset(dataset(), dir / "cut", c, false, /*stop_after=*/2);  // the first episode, complete
  evaluateDataset(dataset(), dir / "cut", c, false);
  const auto names = [](const fs::path& d) {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(d / "recordings")) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  };
  EXPECT_EQ(names(dir / "cut"), names(dir / "full"));
  EXPECT_EQ(names(dir / "full").size(), 1u);
}

// Before: temporaries of a killed evaluation stayed in its folder for good.
TEST(Evaluation, ResumingRemovesTemporariesOfKilledRuns) {
  const auto dir = test::tempDir("stale");
  EvalConfig c = tinyConfig();
  c.pictures = true;
  evaluateDataset(dataset(), dir / "out", c, false);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path pictures = fs::directory_iterator(dir / "out" / "pictures")->path();
  const fs::path stale_file = pictures / fmt::format(".run.png.tmp-{}-0", dead);
  const fs::path stale_dir = dir / "out" / "recordings" / "ep" / fmt::format(".run.tmp-{}-1", dead);
  test::writeBytes(stale_file, "partial");
  fs::create_directories(stale_dir / "frames");
  EXPECT_EQ(evaluateDataset(dataset(), dir / "out", c, false).runs_done, 0);
  EXPECT_FALSE(fs::exists(stale_file));
  EXPECT_FALSE(fs::exists(stale_dir));
}

TEST(Evaluation, UnknownStartNoGtRunsRecordIt) {
  const auto dir = test::tempDir("unknown_start");
  EvalConfig c = smallConfig();
  c.controllers = {nav::ControllerKind::kTango};
  c.goal_sources = {nav::GoalSourceKind::kTopological};
  c.max_steps = 20;  // bookkeeping: the localiser starts without the teach image and the result says so
  c.start_image = StartImage::kUnknown;
  evaluateDataset(dataset(), dir, c, false);
  const auto results = readResults(dir / "results.jsonl");
  ASSERT_EQ(results.size(), 2u);
  for (const auto& r : results) {
    EXPECT_EQ(r.start_image, StartImage::kUnknown);
    EXPECT_NE(r.outcome, Outcome::kError) << r.error;
  }
  c.start_image = StartImage::kKnown;  // another configuration: refused in the same folder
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


TEST(Evaluation, RecordsFailuresAndChosenEpisodes) {
  const auto dir = test::tempDir("record");
  EvalConfig c = test::shortRunConfig({"gt-metric"}, 40);
  c.record_failures = true;
  evaluateDataset(dataset(), dir / "failures", c, false);
  int failed = 0;
  for (const auto& r : readResults(dir / "failures/results.jsonl")) {
    const fs::path rec = dir / "failures/recordings" / r.key.episode_id /
                         fmt::format("{}_{}_{}_{}_{}", enumName(r.key.controller), enumName(r.key.goal_source),
                                     enumName(r.key.difficulty), enumName(r.key.goals), r.key.max_steps);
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
  c.controllers = {nav::ControllerKind::kTango};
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
