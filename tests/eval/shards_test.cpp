#include "eval/shards.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

TEST(Shards, ParsesIOfN) {
  EXPECT_EQ(parseShard("0/1"), (Shard{0, 1}));
  EXPECT_EQ(parseShard("3/4"), (Shard{3, 4}));
  EXPECT_EQ(parseShard("3/4").str(), "3/4");
  for (const char* bad : {"", "1", "4/4", "-1/4", "1/0", "a/2", "1/2x", "1 /2", "/2"})
    EXPECT_THROW(parseShard(bad), Error) << bad;
}

TEST(Shards, EveryScenesGoesToExactlyOneShard) {
  const std::map<std::string, int> runs{{"a", 12}, {"b", 12}, {"c", 6}, {"d", 6}, {"e", 6}, {"f", 1}};
  for (int n : {1, 2, 3, 4, 7}) {
    std::map<std::string, int> owner;
    for (int i = 0; i < n; ++i)
      for (const auto& scene : scenesOfShard(runs, {i, n})) EXPECT_TRUE(owner.emplace(scene, i).second) << scene;
    EXPECT_EQ(owner.size(), runs.size()) << n << " shards";
  }
}

TEST(Shards, BalancesRunsGreedilyAndDeterministically) {
  // 43 runs on 3 shards: a (12) → 0, b (12) → 1, then c, d, e (6 each) → 2, 2, 0 and f
  // (1) → 1: loads 18, 13, 12, within one scene's runs of each other.
  const std::map<std::string, int> runs{{"a", 12}, {"b", 12}, {"c", 6}, {"d", 6}, {"e", 6}, {"f", 1}};
  EXPECT_EQ(scenesOfShard(runs, {0, 3}), (std::set<std::string>{"a", "e"}));
  EXPECT_EQ(scenesOfShard(runs, {1, 3}), (std::set<std::string>{"b", "f"}));
  EXPECT_EQ(scenesOfShard(runs, {2, 3}), (std::set<std::string>{"c", "d"}));
  EXPECT_TRUE(scenesOfShard({{"a", 1}}, {1, 2}).empty());  // more shards than scenes
  EXPECT_THROW(scenesOfShard(runs, {3, 3}), Error);
}

TEST(Shards, ShardFileRoundTripsAndRefusesAnotherShard) {
  const auto dir = test::tempDir("shard");
  EXPECT_FALSE(readShardFile(dir).has_value());
  checkOrStoreShardFile(dir, {1, 2}, 5);
  checkOrStoreShardFile(dir, {1, 2}, 5);  // resuming the same shard
  const auto f = readShardFile(dir);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->shard, (Shard{1, 2}));
  EXPECT_EQ(f->runs, 5);
  EXPECT_THROW(checkOrStoreShardFile(dir, {0, 2}, 5), Error);
  EXPECT_THROW(checkOrStoreShardFile(dir, {1, 2}, 6), Error);
  test::writeBytes(dir / kShardFile, "{\"shard\": \"2/2\", \"runs\": 5}");
  EXPECT_THROW(readShardFile(dir), Error);
  test::writeBytes(dir / kShardFile, "not json");
  EXPECT_THROW(readShardFile(dir), Error);
}

}  // namespace
}  // namespace tango::eval
