// `tango dataset make --scenes`, `dataset check --scenes-root` and `eval --scenes-root` on
// HM3D-layout folders the test writes, run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/hm3d_fixtures.hpp"
#include "sim/house_generator.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

// A failure ends in a "tango: error: ..." line naming `needle` (warnings may come first).
void expectError(const test::CommandRun& r, const std::string& needle) { test::expectCommandError(r, needle, false); }

// results.jsonl lines without their wall time (the rest is deterministic).
std::vector<nlohmann::json> results(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::istringstream in(test::readBytes(file));
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line);
    j.erase("wall_time_s");
    out.push_back(j);
  }
  return out;
}

std::size_t lines(const fs::path& file) {
  const std::string text = test::readBytes(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(DatasetScenesCommand, MakesAMovableDatasetFromHm3dFoldersAndEvaluatesIt) {
  const fs::path dir = test::tempDir("scenes");
  test::writeSceneAsHm3d(sim::generateHouse(4), dir / "data/hm3d/val/00800-ABCDEFGHIJK", "ABCDEFGHIJK");
  fs::create_directories(dir / "data/own");
  test::writeBytes(dir / "data/own/bare_floor.obj", "o floor\nv 0 0 0\nv 0 0 9\nv 9 0 9\nv 9 0 0\nf 1 2 3 4\n");
  const fs::path data = dir / "data";
  const test::CommandRun made = test::runTango("dataset make --scenes " + (data / "hm3d").string() + " " +
                                               (data / "own").string() + " --episodes-per-scene 1 --seed 2 -q --out " +
                                               (data / "ds").string());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_NE(made.output.find("wrote 1 episodes from 1 scenes (1 skipped)"), std::string::npos) << made.output;
  EXPECT_NE(made.output.find("skipped scene bare_floor: "), std::string::npos) << made.output;
  const auto index = nlohmann::json::parse(test::readBytes(data / "ds/dataset.json"));
  EXPECT_EQ(index["scenes_root"], "..");  // the scenes' common parent, data/
  EXPECT_EQ(index["version"], 2);

  // The whole data/ folder moves: the dataset still finds its scenes and evaluates.
  fs::rename(data, dir / "moved");
  const fs::path ds = dir / "moved/ds";
  const test::CommandRun check = test::runTango("dataset check --scenes " + ds.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const std::string eval_args =
      " --goal-source gt-metric --controllers tango --difficulty easy --no-pictures -q --threads 1 --out ";
  const test::CommandRun eval = test::runTango("eval --dataset " + ds.string() + eval_args + (dir / "ev1").string());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_EQ(lines(dir / "ev1/results.jsonl"), 1u);

  // Scenes moved apart from the dataset: named in the error, found again with --scenes-root.
  fs::create_directories(dir / "far");
  fs::rename(dir / "moved/hm3d", dir / "far/hm3d");
  expectError(test::runTango("dataset check --scenes " + ds.string()), "00800-ABCDEFGHIJK");
  EXPECT_EQ(test::runTango("dataset check --scenes " + ds.string() + " --scenes-root " + (dir / "far").string()).exit_code,
            0);
  const test::CommandRun apart = test::runTango("eval --dataset " + ds.string() + " --scenes-root " +
                                                (dir / "far").string() + eval_args + (dir / "ev2").string());
  ASSERT_EQ(apart.exit_code, 0) << apart.output;
  EXPECT_EQ(results(dir / "ev1/results.jsonl"), results(dir / "ev2/results.jsonl"));
  EXPECT_EQ(results(dir / "ev1/results.jsonl").at(0)["outcome"].get<std::string>() == "error", false);
}

TEST(DatasetScenesCommand, EvalGeneratesFromScenes) {
  const fs::path dir = test::tempDir("generate");
  test::writeSceneAsHm3d(sim::generateHouse(4), dir / "val/00800-ABCDEFGHIJK", "ABCDEFGHIJK");
  const std::string eval = "eval --scenes " + (dir / "val").string() +
                           " --episodes-per-scene 1 --goal-source gt-metric --controllers tango "
                           "--difficulty easy --no-pictures -q --threads 1 --out " + (dir / "ev").string();
  const test::CommandRun r = test::runTango(eval);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "ev/dataset/dataset.json"));
  EXPECT_EQ(lines(dir / "ev/results.jsonl"), 1u);
  const test::CommandRun again = test::runTango(eval);  // the same scenes: resumes
  ASSERT_EQ(again.exit_code, 0) << again.output;
  // Before: OUT/dataset made from other scene files was reused as long as the settings matched.
  test::writeSceneAsHm3d(sim::generateHouse(5), dir / "val/00801-LMNOPQRSTUV", "LMNOPQRSTUV");
  expectError(test::runTango(eval), "was made from other scenes (ABCDEFGHIJK): expected ABCDEFGHIJK, LMNOPQRSTUV");
}

TEST(DatasetScenesCommand, NamesBadInput) {
  const fs::path dir = test::tempDir("bad");
  const std::string out = " --out " + (dir / "ds").string();
  expectError(test::runTango("dataset make --scenes " + (dir / "nowhere").string() + out), "does not exist");
  fs::create_directories(dir / "empty");
  expectError(test::runTango("dataset make --scenes " + (dir / "empty").string() + out), "holds no mesh");
  test::writeBytes(dir / "room.obj", "o floor\nv 0 0 0\nv 0 0 9\nv 9 0 9\nf 1 2 3\n");
  expectError(test::runTango("dataset make --houses 2 --scenes " + (dir / "room.obj").string() + out), "not both");
  expectError(test::runTango("dataset make --episodes-per-scene 2" + out), "need --scenes");
  expectError(test::runTango("dataset make --scenes " + (dir / "room.obj").string() + out), "none of the 1 scenes");
  expectError(test::runTango("dataset make --scenes " + (dir / "room.obj").string() +
                             " --set mesh_import.semantic_max_distance_m=0" + out),
              "semantic_max_distance_m");
  expectError(test::runTango("dataset make --scenes " + (dir / "room.obj").string() + " --scenes-root " +
                             (dir / "empty").string() + out),
              "outside the scenes root");
  expectError(test::runTango("eval --dataset x --scenes " + (dir / "room.obj").string() + " --out " +
                             (dir / "ev").string()),
              "exactly one of");
  EXPECT_FALSE(fs::exists(dir / "ds" / "dataset.json"));
}

}  // namespace
}  // namespace tango
