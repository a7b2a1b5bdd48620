// `tango dataset import-reference`, run as a user would: the paper's own 108 episodes
// (when this machine has hm3d_iin_val.zip) in stand-in scenes named like their HM3D
// scenes, then `tango eval` on the imported dataset; and its bad-input errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "sim/hm3d_fixtures.hpp"
#include "sim/reference_episodes.hpp"
#include "sim/reference_fixtures.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

// A failure ends in a "tango: error: ..." line naming `needle` (warnings may come first).
void expectError(const test::CommandRun& r, const std::string& needle) { test::expectCommandError(r, needle, false); }

TEST(ImportReferenceCommand, ThePapersEpisodesImportIntoStandInScenesAndEvaluate) {
  const auto zip = test::referenceArchive();
  if (!zip) GTEST_SKIP() << "hm3d_iin_val.zip not found (set TANGO_REFERENCE_EPISODES)";
  const std::vector<sim::ReferenceEpisode> all = sim::readReferenceEpisodes(*zip);
  ASSERT_EQ(all.size(), 108u);
  // The first episode of three scenes gets a stand-in scene (HM3D's val/<nnnnn-id>/ layout):
  // a floor under its teach poses and its goal object in front of the last one.
  const fs::path dir = test::tempDir("paper");
  std::vector<const sim::ReferenceEpisode*> chosen;
  std::set<std::string> scenes;
  for (const auto& e : all)
    if (chosen.size() < 3 && scenes.insert(e.scene).second) chosen.push_back(&e);
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const sim::ReferenceEpisode& e = *chosen[k];
    test::writeSceneAsHm3d(test::standInScene(e.poses, e.goal_instance_id, e.category),
                           dir / "val" / fmt::format("{:05d}-{}", 800 + k, e.scene), e.scene, 0.5);
  }
  const test::CommandRun r = test::runTango("dataset import-reference --episodes " + zip->string() + " --scenes " +
                                            (dir / "val").string() + " -q --out " + (dir / "ds").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("imported 3 of 108 episodes (3 scenes)"), std::string::npos) << r.output;
  const auto index = nlohmann::json::parse(test::readBytes(dir / "ds/dataset.json"));
  EXPECT_EQ(index["kind"], "reference");
  EXPECT_EQ(index["source"], "hm3d_iin_val.zip");
  EXPECT_EQ(index["skipped_scenes"].size(), 33u);  // 36 scenes, 3 stand-ins
  EXPECT_EQ(index["skipped_episodes"].size(), 105u);
  ASSERT_EQ(index["episodes"].size(), 3u);
  for (const sim::ReferenceEpisode* e : chosen) {
    const auto ep = nlohmann::json::parse(test::readBytes(dir / "ds" / e->name / "episode.json"));
    const auto& poses = ep["teach"]["poses"];
    ASSERT_EQ(poses.size(), e->poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(poses[i]["position"][c].get<double>(), e->positions[i][c], 1e-6);  // the agent state, exactly
      const auto& q = e->rotations[i];  // heading of the rotated forward axis (-z)
      const Eigen::Vector3d forward = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized() * Eigen::Vector3d(0, 0, -1);
      const double yaw = std::atan2(-forward.x(), -forward.z());
      EXPECT_NEAR(std::remainder(poses[i]["yaw_rad"].get<double>() - yaw, 2.0 * M_PI), 0.0, 1e-6);
    }
    EXPECT_EQ(ep["goal"]["instance_id"], e->goal_instance_id);
    EXPECT_EQ(ep["goal"]["category"], e->category);
    EXPECT_EQ(ep["scene"]["kind"], "hm3d");
  }
  const test::CommandRun check = test::runTango("dataset check --scenes " + (dir / "ds").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;  // the poses lie on the stand-ins' navmeshes
  const test::CommandRun eval = test::runTango("eval --dataset " + (dir / "ds").string() +
                                               " --goal-source gt-metric --controllers tango --difficulty easy,hard "
                                               "--no-pictures -q --out " + (dir / "ev").string());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  std::istringstream in(test::readBytes(dir / "ev/results.jsonl"));
  int runs = 0;
  for (std::string line; std::getline(in, line); ++runs)
    EXPECT_NE(nlohmann::json::parse(line)["outcome"], "error") << line;
  EXPECT_EQ(runs, 6);  // 3 episodes x 2 difficulties
}

TEST(ImportReferenceCommand, NamesBadInput) {
  const fs::path dir = test::tempDir("bad");
  fs::create_directories(dir / "scenes");
  test::writeBytes(dir / "scenes/room.obj", "o floor\nv 0 0 0\nv 0 0 9\nv 9 0 9\nf 1 2 3\n");
  const std::string scenes = " --scenes " + (dir / "scenes").string() + " --out " + (dir / "ds").string();
  expectError(test::runTango("dataset import-reference --episodes " + (dir / "none.zip").string() + scenes),
              "does not exist");
  test::writeBytes(dir / "fake.zip", "not a zip");
  expectError(test::runTango("dataset import-reference --episodes " + (dir / "fake.zip").string() + scenes),
              "not a readable zip archive");
  test::writeZip(dir / "one.zip", {{"r/AAAAAAAAAAA_0000000_chair_3_/agent_states.npy",
                                    test::agentStatesNpy({{0, 0, 0}}, {{1, 0, 0, 0}})}});
  expectError(test::runTango("dataset import-reference --episodes " + (dir / "one.zip").string() + scenes),
              "scene 'AAAAAAAAAAA' not found");
  test::writeBytes(dir / "bad.json", "{\"episodes\": 3}");
  expectError(test::runTango("dataset import-reference --episodes " + (dir / "bad.json").string() + scenes),
              "'episodes': expected an array");
  EXPECT_NE(test::runTango("dataset import-reference --episodes x.zip").exit_code, 0);  // --scenes, --out required
  EXPECT_FALSE(fs::exists(dir / "ds" / "dataset.json"));
}

}  // namespace
}  // namespace tango
