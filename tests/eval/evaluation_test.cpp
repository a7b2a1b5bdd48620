#include "eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/file_lock.hpp"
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

using test::errorOf;

EvalConfig tinyConfig() {
  EvalConfig c = smallConfig();
  c.controllers = {"robohop"};
  c.goal_sources = {"gt-metric"};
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
  c.difficulties = {"easy", "hard"};  // two runs per episode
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
