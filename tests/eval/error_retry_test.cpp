#include "eval/error_retry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "eval/evaluation.hpp"
#include "eval/results_store.hpp"
#include "sim/dataset_maker.hpp"
#include "results_test_util.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

EvalConfig smallConfig() { return test::shortRunConfig({"gt-metric"}, 30); }

TEST(ErrorRetry, ErrorRowsAreRunAgainOnResume) {
  const auto dir = test::tempDir("retry");
  const fs::path ds = test::makeSmallDataset("retry_dataset", 1, 2);
  evaluateDataset(ds, dir / "full", smallConfig(), false);
  // An earlier evaluation that failed one run (as a missing model or a bug would): the
  // robohop line says error.
  fs::create_directories(dir / "cut");
  fs::copy_file(dir / "full/config.yaml", dir / "cut/config.yaml");
  fs::copy_file(dir / "full" / kOutputMarker, dir / "cut" / kOutputMarker);  // tango's own results folder
  std::string text;
  for (auto r : readResults(dir / "full/results.jsonl")) {
    if (r.key.controller == nav::ControllerKind::kRoboHop) {
      r.outcome = Outcome::kError;
      r.error = "perception.dnn.fastsam.model 'x.onnx' cannot be read";
    }
    text += toJson(r).dump() + "\n";
  }
  test::writeBytes(dir / "cut/results.jsonl", text);
  const EvalSummary s = evaluateDataset(ds, dir / "cut", smallConfig(), false);
  EXPECT_EQ(s.runs_retried, 1);
  EXPECT_EQ(s.runs_skipped, 1);  // the tango run was fine
  EXPECT_EQ(s.runs_done, 1);
  EXPECT_EQ(test::comparableResults(dir / "cut/results.jsonl"), test::comparableResults(dir / "full/results.jsonl"));
  EXPECT_EQ(dropErrorRuns(dir / "cut/results.jsonl"), 0);  // nothing left to retry
}

TEST(ErrorRetry, DropsOnlyErrorLines) {
  const auto dir = test::tempDir("drop");
  EXPECT_EQ(dropErrorRuns(dir / "none.jsonl"), 0);
  EpisodeResult ok, bad;
  ok.key = test::runKey("e1", "tango", "gt-metric", "easy", "teach", 30);
  ok.outcome = Outcome::kSuccess;
  bad.key = test::runKey("e2", "tango", "gt-metric", "easy", "teach", 30);
  test::writeBytes(dir / "r.jsonl", toJson(ok).dump() + "\n" + toJson(bad).dump() + "\n");
  EXPECT_EQ(dropErrorRuns(dir / "r.jsonl"), 1);
  const auto left = readResults(dir / "r.jsonl");
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].key, ok.key);
  test::writeBytes(dir / "r.jsonl", "{broken\n");
  EXPECT_THROW(dropErrorRuns(dir / "r.jsonl"), Error);
}

}  // namespace
}  // namespace tango::eval
