// `tango dataset make|check` and `tango scene show`, run as a user would.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

// A failure is one "tango: error: ..." line containing `needle`.
void expectError(const test::CommandRun& r, const std::string& needle) { test::expectCommandError(r, needle); }

class DatasetCommand : public ::testing::Test {
 protected:
  // One small dataset shared by the tests of this suite (2 houses × 1 episode).
  static void SetUpTestSuite() {
    dir_ = test::processFixtureDir("DatasetCommand") / "ds";
    made_ = test::runTango("dataset make --houses 2 --episodes-per-house 1 --seed 5 -q --out " + dir_.string());
  }
  static fs::path dir_;
  static test::CommandRun made_;
};
fs::path DatasetCommand::dir_;
test::CommandRun DatasetCommand::made_;

TEST_F(DatasetCommand, MakesAndChecksADataset) {
  ASSERT_EQ(made_.exit_code, 0) << made_.output;
  EXPECT_NE(made_.output.find("wrote 2 episodes from 2 houses"), std::string::npos) << made_.output;
  const auto index = nlohmann::json::parse(test::readBytes(dir_ / "dataset.json"));
  EXPECT_EQ(index["format"], "tango-dataset");
  ASSERT_EQ(index["episodes"].size(), 2u);
  for (const auto& name : index["episodes"]) {
    const fs::path ep = dir_ / name.get<std::string>();
    EXPECT_TRUE(fs::is_regular_file(ep / "episode.json"));
    EXPECT_TRUE(fs::is_regular_file(ep / "images" / "00000.png"));
  }
  const test::CommandRun check = test::runTango("dataset check --scenes " + dir_.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("2 episodes"), std::string::npos) << check.output;
}

TEST_F(DatasetCommand, ShowsAnEpisodeTopDown) {
  ASSERT_EQ(made_.exit_code, 0) << made_.output;
  const auto index = nlohmann::json::parse(test::readBytes(dir_ / "dataset.json"));
  const fs::path out = test::tempDir("show") / "top.png";
  const std::string ep = (dir_ / index["episodes"][0].get<std::string>()).string();
  const test::CommandRun r = test::runTango("scene show --episode " + ep + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::file_size(out), 1000u);
  const test::CommandRun house = test::runTango("scene show --house 3 --set top_down.metres_per_pixel=0.1 --out " + out.string());
  EXPECT_EQ(house.exit_code, 0) << house.output;
}

TEST_F(DatasetCommand, CheckNamesTheDamagedFile) {
  ASSERT_EQ(made_.exit_code, 0) << made_.output;
  const fs::path copy = test::tempDir("damaged") / "ds";
  fs::copy(dir_, copy, fs::copy_options::recursive);
  const auto index = nlohmann::json::parse(test::readBytes(copy / "dataset.json"));
  const fs::path ep = copy / index["episodes"][1].get<std::string>();
  fs::remove(ep / "instances" / "00003.png");
  expectError(test::runTango("dataset check " + copy.string()), "instances/ has");
  test::writeBytes(ep / "episode.json", "{\"format\": \"tango-episode\"");
  expectError(test::runTango("dataset check " + copy.string()), "episode.json");
  expectError(test::runTango("scene show --episode " + ep.string() + " --out " + (copy / "x.png").string()), "not valid JSON");
}

TEST(SceneCommand, ShowsAMeshFile) {
  const fs::path dir = test::tempDir("mesh");
  // A 6×6 m floor (facing up) and a box named chair, in OBJ.
  test::writeBytes(dir / "room.obj",
                   "o floor\nv 0 0 0\nv 0 0 6\nv 6 0 6\nv 6 0 0\nf 1 2 3 4\n"
                   "o chair\nv 2 0 2\nv 2 0.8 2\nv 2.5 0.8 2\nv 2.5 0 2\nf 5 6 7 8\n");
  const test::CommandRun r = test::runTango("scene show --mesh " + (dir / "room.obj").string() + " --out " + (dir / "top.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("mesh '"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "top.png"));
  // --config reaches the same settings as --set; a bad value names its key.
  test::writeBytes(dir / "scene.yaml", "navmesh:\n  agent_radius_m: -1\n");
  test::expectCommandError(test::runTango("scene show --mesh " + (dir / "room.obj").string() + " --config " +
                                          (dir / "scene.yaml").string() + " --out " + (dir / "top2.png").string()),
                           "navmesh.agent_radius_m = -1");
}

TEST(DatasetCommandArgs, RejectsBadArguments) {
  const fs::path dir = test::tempDir("args");
  expectError(test::runTango("dataset make --houses 0 --out " + (dir / "a").string()), "houses = 0");
  expectError(test::runTango("dataset make --episodes-per-house -1 --out " + (dir / "a").string()), "episodes_per_house = -1");
  expectError(test::runTango("dataset make --set episode.max_poses=abc --out " + (dir / "a").string()), "episode.max_poses");
  expectError(test::runTango("dataset make --set episode.nonsense=1 --out " + (dir / "a").string()), "unknown key");
  expectError(test::runTango("dataset make --config " + (dir / "missing.yaml").string() + " --out " + (dir / "a").string()),
              "missing.yaml");
  test::writeBytes(dir / "file", "x");
  expectError(test::runTango("dataset make --houses 1 --out " + (dir / "file").string()), "is not a folder");
  fs::create_directories(dir / "full");
  test::writeBytes(dir / "full" / "keep.txt", "x");
  expectError(test::runTango("dataset make --houses 1 --out " + (dir / "full").string()), "tango did not write");
  EXPECT_TRUE(fs::is_regular_file(dir / "full" / "keep.txt"));
  EXPECT_NE(test::runTango("dataset make --houses 1").exit_code, 0);  // --out is required (CLI11 message)
  expectError(test::runTango("dataset check " + (dir / "nowhere").string()), "missing dataset.json");
  expectError(test::runTango("scene show --out " + (dir / "x.png").string()), "expected --house SEED, --mesh FILE or --episode DIR");
  expectError(test::runTango("scene show --house 1 --mesh x.obj --out " + (dir / "x.png").string()), "not both");
  expectError(test::runTango("scene show --mesh " + (dir / "none.obj").string() + " --out " + (dir / "x.png").string()),
              "none.obj");
  expectError(test::runTango("scene show --episode " + (dir / "nowhere").string() + " --out " + (dir / "x.png").string()),
              "missing episode.json");
}

}  // namespace
}  // namespace tango
