// `tango dataset make|check` and `tango scene show`, run as a user would.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

struct CommandRun {
  int code = -1;
  std::string output;  // stdout and stderr
};

CommandRun tango(const std::string& args) {
  CommandRun r;
  FILE* pipe = ::popen((test::tangoExe() + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A failure is one "tango: error: ..." line containing `needle`.
void expectError(const CommandRun& r, const std::string& needle) {
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tango: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

class DatasetCommand : public ::testing::Test {
 protected:
  // One small dataset shared by the tests of this suite (2 houses × 1 episode).
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / "tango_tests" / "DatasetCommand" / "ds";
    fs::remove_all(dir_);
    made_ = tango("dataset make --houses 2 --episodes-per-house 1 --seed 5 -q --out " + dir_.string());
  }
  static fs::path dir_;
  static CommandRun made_;
};
fs::path DatasetCommand::dir_;
CommandRun DatasetCommand::made_;

TEST_F(DatasetCommand, MakesAndChecksADataset) {
  ASSERT_EQ(made_.code, 0) << made_.output;
  EXPECT_NE(made_.output.find("wrote 2 episodes from 2 houses"), std::string::npos) << made_.output;
  const auto index = nlohmann::json::parse(test::readBytes(dir_ / "dataset.json"));
  EXPECT_EQ(index["format"], "tango-dataset");
  ASSERT_EQ(index["episodes"].size(), 2u);
  for (const auto& name : index["episodes"]) {
    const fs::path ep = dir_ / name.get<std::string>();
    EXPECT_TRUE(fs::is_regular_file(ep / "episode.json"));
    EXPECT_TRUE(fs::is_regular_file(ep / "images" / "00000.png"));
  }
  const CommandRun check = tango("dataset check --scenes " + dir_.string());
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("2 episodes"), std::string::npos) << check.output;
}

TEST_F(DatasetCommand, ShowsAnEpisodeTopDown) {
  ASSERT_EQ(made_.code, 0) << made_.output;
  const auto index = nlohmann::json::parse(test::readBytes(dir_ / "dataset.json"));
  const fs::path out = test::tempDir("show") / "top.png";
  const std::string ep = (dir_ / index["episodes"][0].get<std::string>()).string();
  const CommandRun r = tango("scene show --episode " + ep + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_GT(fs::file_size(out), 1000u);
  const CommandRun house = tango("scene show --house 3 --set top_down.metres_per_pixel=0.1 --out " + out.string());
  EXPECT_EQ(house.code, 0) << house.output;
}

TEST_F(DatasetCommand, CheckNamesTheDamagedFile) {
  ASSERT_EQ(made_.code, 0) << made_.output;
  const fs::path copy = test::tempDir("damaged") / "ds";
  fs::copy(dir_, copy, fs::copy_options::recursive);
  const auto index = nlohmann::json::parse(test::readBytes(copy / "dataset.json"));
  const fs::path ep = copy / index["episodes"][1].get<std::string>();
  fs::remove(ep / "instances" / "00003.png");
  expectError(tango("dataset check " + copy.string()), "instances/ has");
  test::writeBytes(ep / "episode.json", "{\"format\": \"tango-episode\"");
  expectError(tango("dataset check " + copy.string()), "episode.json");
  expectError(tango("scene show --episode " + ep.string() + " --out " + (copy / "x.png").string()), "not valid JSON");
}

TEST(SceneCommand, ShowsAMeshFile) {
  const fs::path dir = test::tempDir("mesh");
  // A 6×6 m floor (facing up) and a box named chair, in OBJ.
  test::writeBytes(dir / "room.obj",
                   "o floor\nv 0 0 0\nv 0 0 6\nv 6 0 6\nv 6 0 0\nf 1 2 3 4\n"
                   "o chair\nv 2 0 2\nv 2 0.8 2\nv 2.5 0.8 2\nv 2.5 0 2\nf 5 6 7 8\n");
  const CommandRun r = tango("scene show --mesh " + (dir / "room.obj").string() + " --out " + (dir / "top.png").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mesh '"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "top.png"));
}

TEST(DatasetCommandArgs, RejectsBadArguments) {
  const fs::path dir = test::tempDir("args");
  expectError(tango("dataset make --houses 0 --out " + (dir / "a").string()), "dataset.houses = 0");
  expectError(tango("dataset make --episodes-per-house -1 --out " + (dir / "a").string()), "dataset.episodes_per_house");
  expectError(tango("dataset make --set episode.max_poses=abc --out " + (dir / "a").string()), "episode.max_poses");
  expectError(tango("dataset make --set episode.nonsense=1 --out " + (dir / "a").string()), "unknown key");
  expectError(tango("dataset make --config " + (dir / "missing.yaml").string() + " --out " + (dir / "a").string()),
              "missing.yaml");
  test::writeBytes(dir / "file", "x");
  expectError(tango("dataset make --houses 1 --out " + (dir / "file").string()), "is a file");
  fs::create_directories(dir / "full");
  test::writeBytes(dir / "full" / "keep.txt", "x");
  expectError(tango("dataset make --houses 1 --out " + (dir / "full").string()), "without dataset.json");
  EXPECT_TRUE(fs::is_regular_file(dir / "full" / "keep.txt"));
  EXPECT_NE(tango("dataset make --houses 1").code, 0);  // --out is required (CLI11 message)
  expectError(tango("dataset check " + (dir / "nowhere").string()), "missing dataset.json");
  expectError(tango("scene show --out " + (dir / "x.png").string()), "expected --house SEED, --mesh FILE or --episode DIR");
  expectError(tango("scene show --house 1 --mesh x.obj --out " + (dir / "x.png").string()), "not both");
  expectError(tango("scene show --mesh " + (dir / "none.obj").string() + " --out " + (dir / "x.png").string()),
              "none.obj");
  expectError(tango("scene show --episode " + (dir / "nowhere").string() + " --out " + (dir / "x.png").string()),
              "missing episode.json");
}

}  // namespace
}  // namespace tango
