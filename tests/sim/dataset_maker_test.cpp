#include "sim/dataset_maker.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>

#include "core/error.hpp"
#include "sim/episode_generator.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

// Two houses, one episode each, small teach images: keeps the test to a few seconds.
DatasetConfig smallConfig() {
  DatasetConfig c;
  c.houses = 2;
  c.episodes_per_house = 1;
  c.seed = 21;
  c.episode.teach_camera.width = 64;
  c.episode.teach_camera.height = 48;
  return c;
}

// Every file under `a` exists under `b` with the same bytes, and vice versa.
void expectSameTree(const fs::path& a, const fs::path& b) {
  std::size_t files = 0;
  for (const auto& f : fs::recursive_directory_iterator(a)) {
    if (!f.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(f.path(), a);
    ASSERT_TRUE(fs::is_regular_file(b / rel)) << rel;
    EXPECT_EQ(test::readBytes(f.path()), test::readBytes(b / rel)) << rel;
  }
  std::size_t other = 0;
  for (const auto& f : fs::recursive_directory_iterator(b)) other += f.is_regular_file();
  EXPECT_EQ(files, other);
}

TEST(MakeDataset, SameBytesOnOneThreadAndMany) {
  const fs::path dir = test::tempDir("make");
  const DatasetConfig c = smallConfig();
  const DatasetIndex many = makeDataset(dir / "many", c);
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    makeDataset(dir / "one", c);
  }
  ASSERT_EQ(many.episodes.size(), 2u);
  EXPECT_EQ(many.house_seeds.size(), 2u);
  // Candidate k has house seed deriveSeed(seed, k); with seed 21 both first candidates are usable.
  EXPECT_TRUE(many.skipped_house_seeds.empty());
  EXPECT_EQ(many.house_seeds, (std::vector<std::uint64_t>{deriveSeed(21, 0), deriveSeed(21, 1)}));
  expectSameTree(dir / "many", dir / "one");
  // Everything written loads back and matches the index.
  const DatasetIndex index = loadDatasetIndex(dir / "one");
  EXPECT_EQ(index.episodes, many.episodes);
  for (const auto& name : index.episodes) {
    const EpisodeFolder f = loadEpisodeFolder(dir / "one" / name);
    EXPECT_EQ(f.episode.id, name);
    EXPECT_EQ(f.frames.size(), f.episode.teach_poses.size());
    EXPECT_EQ(f.frames.front().rgb.cols, 64);
  }
  // Making it again over an earlier dataset replaces it.
  EXPECT_NO_THROW(makeDataset(dir / "one", c));
}

TEST(MakeDataset, GivesUpAfterTooManyUnusableHouses) {
  const fs::path dir = test::tempDir("give_up");
  DatasetConfig c = smallConfig();
  c.houses = 1;
  c.max_skipped_houses = 0;
  c.episode.min_start_distance_m = 80.0;  // no house is that large
  c.episode.max_start_distance_m = 90.0;
  c.episode.max_start_tries = 5;
  c.episode.max_goal_tries = 2;
  try {
    makeDataset(dir / "ds", c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 house candidates unusable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "ds"));  // nothing half-written
  c = smallConfig();
  c.houses = 0;
  EXPECT_THROW(makeDataset(dir / "ds", c), Error);
  EXPECT_THROW(checkDatasetOutput(__FILE__), Error);  // a file, not a folder
}

}  // namespace
}  // namespace tango::sim
