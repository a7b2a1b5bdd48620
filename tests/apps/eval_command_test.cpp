// `tango eval` setup errors, --episodes / --shard, `eval merge` and `eval report`, run as a
// user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

// 2 houses x 1 episode, made once per test process.
const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path d = test::processFixtureDir("eval_command") / "ds";
    const test::CommandRun r =
        test::runTango("dataset make --houses 2 --episodes-per-house 1 --seed 4 -q --threads 1 --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// One controller, gt-metric, easy, 30 steps: one short run per episode.
std::string evalArgs(const fs::path& out) {
  return "eval --dataset " + dataset().string() +
         " --controllers tango --goal-source gt-metric --difficulty easy --max-steps 30 --no-pictures -q "
         "--threads 1 --out " +
         out.string();
}

std::size_t lines(const fs::path& file) {
  const std::string text = test::readBytes(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(EvalCommand, SetupErrorsFailBeforeAnyRun) {
  const fs::path dir = test::tempDir("setup");
  // --perception dnn without its model: one error line, exit 1, nothing in the results folder.
  const test::CommandRun r = test::runTango(
      "eval --dataset " + dataset().string() + " --goal-source no-gt --perception dnn --set perception.dnn.fastsam.model=" +
      (dir / "missing_fastsam.onnx").string() + " --controllers tango --difficulty easy -q --out " +
      (dir / "ev").string());
  test::expectCommandError(r, "missing_fastsam.onnx", false);
  EXPECT_NE(r.output.find("no-gt perception (--perception dnn) cannot be set up"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "ev" / "results.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "ev" / "config.yaml"));  // a fixed rerun is not "a different configuration"
  // A bad selection fails as early.
  test::expectCommandError(test::runTango(evalArgs(dir / "e1") + " --episodes nope"), "'nope' is not an episode");
  test::expectCommandError(test::runTango(evalArgs(dir / "e2") + " --shard 2/2"), "--shard '2/2'");
  test::expectCommandError(test::runTango(evalArgs(dir / "e3") + " --episodes @" + (dir / "none.txt").string()),
                           "none.txt");
}

TEST(EvalCommand, EpisodesSelectsRuns) {
  const fs::path dir = test::tempDir("episodes");
  const test::CommandRun all = test::runTango(evalArgs(dir / "all"));
  ASSERT_EQ(all.exit_code, 0) << all.output;
  ASSERT_EQ(lines(dir / "all/results.jsonl"), 2u);
  // Episode ids are the dataset's episode folders.
  std::vector<std::string> ids;
  for (const auto& e : fs::directory_iterator(dataset()))
    if (e.is_directory()) ids.push_back(e.path().filename().string());
  std::sort(ids.begin(), ids.end());
  ASSERT_EQ(ids.size(), 2u);
  const test::CommandRun picked = test::runTango(evalArgs(dir / "picked") + " --episodes " + ids[1]);
  ASSERT_EQ(picked.exit_code, 0) << picked.output;
  EXPECT_EQ(lines(dir / "picked/results.jsonl"), 1u);
  EXPECT_NE(test::readBytes(dir / "picked/results.jsonl").find(ids[1]), std::string::npos);
}

TEST(EvalCommand, MergeCombinesShardsAndRefusesMixedProvenance) {
  const fs::path dir = test::tempDir("merge");
  for (const char* s : {"0", "1"}) {
    const test::CommandRun r = test::runTango(evalArgs(dir / ("s" + std::string(s))) + " --shard " + s + "/2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const test::CommandRun merged = test::runTango("eval merge " + (dir / "s0").string() + " " + (dir / "s1").string() +
                                                 " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("merged 2 runs from 2 folders"), std::string::npos) << merged.output;
  EXPECT_EQ(test::runTango("eval report " + (dir / "merged").string()).exit_code, 0);
  // Shard 1 again with another controller gain: same runs, other config → refused.
  const test::CommandRun other = test::runTango(evalArgs(dir / "t1") + " --shard 1/2 --set tango.kp=0.3");
  ASSERT_EQ(other.exit_code, 0) << other.output;
  test::expectCommandError(test::runTango("eval merge " + (dir / "s0").string() + " " + (dir / "t1").string() +
                                          " --out " + (dir / "mixed").string()),
                           "config_hash");
  EXPECT_FALSE(fs::exists(dir / "mixed" / "results.jsonl"));
  // A results file whose lines came from two configurations: report refuses it.
  fs::create_directories(dir / "cat");
  fs::copy_file(dir / "s0/config.yaml", dir / "cat/config.yaml");
  test::writeBytes(dir / "cat/results.jsonl",
                   test::readBytes(dir / "s0/results.jsonl") + test::readBytes(dir / "t1/results.jsonl"));
  test::expectCommandError(test::runTango("eval report " + (dir / "cat").string()), "config_hash");
}

}  // namespace
}  // namespace tango
