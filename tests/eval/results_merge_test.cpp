#include "eval/results_merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/evaluation.hpp"
#include "eval/provenance_check.hpp"
#include "eval/results_store.hpp"
#include "sim/dataset_maker.hpp"
#include "results_test_util.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

// 3 houses x 1 episode: 3 scenes of equal run counts, so 2 shards are uneven (2 + 1
// scenes) and 4 shards leave one empty.
const fs::path& dataset() {
  static const fs::path dir = test::makeSmallDataset("merge_dataset", 3, 5);
  return dir;
}

EvalConfig smallConfig() { return test::shortRunConfig({"gt-metric"}, 40); }

// The single-process run, once per test process.
const fs::path& single() {
  static const fs::path dir = [] {
    const fs::path d = test::processFixtureDir("merge_single") / "single";
    evaluateDataset(dataset(), d, smallConfig(), false);
    return d;
  }();
  return dir;
}

std::vector<fs::path> runShards(const fs::path& dir, int n) {
  std::vector<fs::path> dirs;
  for (int i = 0; i < n; ++i) {
    dirs.push_back(dir / ("shard" + std::to_string(i)));
    RunSelection s;
    s.shard = {i, n};
    evaluateDataset(dataset(), dirs.back(), smallConfig(), false, -1, s);
  }
  return dirs;
}

TEST(ResultsMerge, UnevenShardsMergeToTheSingleProcessRun) {
  const auto dir = test::tempDir("uneven");
  for (int n : {2, 4}) {
    const auto shards = runShards(dir / std::to_string(n), n);
    std::vector<std::size_t> sizes;
    for (const auto& s : shards) sizes.push_back(readResults(s / "results.jsonl").size());
    std::sort(sizes.begin(), sizes.end());
    // 2 runs per scene: 2 shards hold 2 and 1 scenes; 4 shards 1, 1, 1 and none.
    EXPECT_EQ(sizes, n == 2 ? (std::vector<std::size_t>{2, 4}) : (std::vector<std::size_t>{0, 2, 2, 2}));
    const fs::path merged = dir / std::to_string(n) / "merged";
    const MergeSummary m = mergeResults(shards, merged);
    EXPECT_EQ(m.runs, 6);
    EXPECT_EQ(m.folders, n);
    EXPECT_EQ(test::comparableResults(merged / "results.jsonl"), test::comparableResults(single() / "results.jsonl"));  // run for run
    const auto results = readResults(merged / "results.jsonl");
    EXPECT_TRUE(std::is_sorted(results.begin(), results.end(),
                               [](const auto& a, const auto& b) { return a.key.str() < b.key.str(); }));
    for (const char* f : {"summary.md", "summary.csv", "summary.png", "config.yaml"})
      EXPECT_TRUE(fs::exists(merged / f)) << f;
  }
}

TEST(ResultsMerge, RefusesMissingDuplicateAndIncompleteShards) {
  const auto dir = test::tempDir("refuse");
  const auto shards = runShards(dir, 2);
  EXPECT_THROW(mergeResults({shards[0]}, dir / "m1"), Error);                          // 1/2 missing
  EXPECT_THROW(mergeResults({shards[0], shards[0], shards[1]}, dir / "m2"), Error);    // given twice
  EXPECT_THROW(mergeResults({shards[0], single()}, dir / "m3"), Error);                // shard + unsharded
  EXPECT_THROW(mergeResults({shards[0], shards[1]}, shards[1]), Error);                // out is an input
  EXPECT_THROW(mergeResults({shards[0], dir / "nothing"}, dir / "m4"), Error);         // not a results folder
  // A shard cut short (an array task that died): resume it first.
  const fs::path cut = dir / "cut";
  RunSelection s;
  s.shard = {0, 2};
  evaluateDataset(dataset(), cut, smallConfig(), false, /*stop_after=*/1, s);
  try {
    mergeResults({cut, shards[1]}, dir / "m5");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("resume it"), std::string::npos) << e.what();
  }
  for (const char* m : {"m1", "m2", "m3", "m4", "m5"}) EXPECT_FALSE(fs::exists(dir / m / "results.jsonl")) << m;
}

TEST(ResultsMerge, RefusesMixedProvenanceAndDuplicateRuns) {
  const auto dir = test::tempDir("provenance");
  // Two disjoint unsharded selections merge; the same runs twice do not.
  const auto index = readResults(single() / "results.jsonl");
  RunSelection first{{index.front().key.episode_id}, {}};
  evaluateDataset(dataset(), dir / "a", smallConfig(), false, -1, first);
  EXPECT_THROW(mergeResults({dir / "a", single()}, dir / "dup"), Error);
  // The same runs recorded by another configuration: refused, naming config_hash.
  EvalConfig other = smallConfig();
  other.tango.kp += 0.05;
  RunSelection rest;
  for (const auto& r : index)
    if (r.key.episode_id != first.episodes[0] &&
        std::find(rest.episodes.begin(), rest.episodes.end(), r.key.episode_id) == rest.episodes.end())
      rest.episodes.push_back(r.key.episode_id);
  ASSERT_EQ(rest.episodes.size(), 2u);  // the dataset's other two episodes
  evaluateDataset(dataset(), dir / "b", other, false, -1, rest);
  try {
    mergeResults({dir / "a", dir / "b"}, dir / "mixed");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("config_hash"), std::string::npos) << e.what();
  }
  // One of a's two lines edited to another tango version: report's check refuses it too.
  std::string text = test::readBytes(dir / "a" / "results.jsonl");
  const auto pos = text.find("\"tango_version\":\"");
  ASSERT_NE(pos, std::string::npos);
  text.insert(pos + 17, "9");
  test::writeBytes(dir / "a" / "results.jsonl", text);
  try {
    requireOneProvenance(dir / "a" / "results.jsonl");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tango versions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tango::eval
