#include "sim/reference_episodes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "sim/reference_fixtures.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

std::array<double, 4> yawQuaternion(double yaw) { return {std::cos(yaw / 2), 0.0, std::sin(yaw / 2), 0.0}; }

TEST(ReferenceEpisodes, ParsesFolderNames) {
  const ReferenceEpisode e = parseReferenceFolderName("6s7QHgap2fW_0000000_tv_monitor_34_");
  EXPECT_EQ(e.name, "6s7QHgap2fW_0000000_tv_monitor_34");
  EXPECT_EQ(e.scene, "6s7QHgap2fW");
  EXPECT_EQ(e.index, 0);
  EXPECT_EQ(e.category, "tv_monitor");
  EXPECT_EQ(e.goal_instance_id, 34u);
  EXPECT_EQ(parseReferenceFolderName("LT9Jq6dN3Ea_0000019_chair_248_").index, 19);
  for (const char* bad : {"6s7QHgap2fW_0000000_tv_monitor_34", "6s7QHgap2fW_000000_chair_3_", "x_0000000_chair_y_",
                          "x_0000000__3_", "x_0000000_chair_0_", "_0000000_chair_3_"})
    EXPECT_NE(test::errorMessage([&] { parseReferenceFolderName(bad); }).find("reference episode folder"), std::string::npos)
        << bad;
}

TEST(ReferenceEpisodes, YawOfHabitatRotations) {
  for (double yaw : {0.0, 0.5, -2.0, 3.0, std::numbers::pi})
    EXPECT_NEAR(wrapAngle(yawOfQuaternion(yawQuaternion(yaw)) - yaw), 0.0, 1e-12) << yaw;
  // A slightly tilted rotation: the heading of its forward axis.
  const double h = 0.3, tilt = 0.05;
  const std::array<double, 4> q{std::cos(h / 2) * std::cos(tilt / 2), std::cos(h / 2) * std::sin(tilt / 2),
                                std::sin(h / 2) * std::cos(tilt / 2), -std::sin(h / 2) * std::sin(tilt / 2)};
  EXPECT_NEAR(yawOfQuaternion(q), h, 1e-9);
  EXPECT_NE(test::errorMessage([] { yawOfQuaternion({2, 0, 0, 0}); }).find("norm 2"), std::string::npos);
  EXPECT_NE(test::errorMessage([] { yawOfQuaternion({std::sqrt(0.5), std::sqrt(0.5), 0, 0}); }).find("up or down"),
            std::string::npos);
}

TEST(ReferenceEpisodes, ReadsAgentStatesAsThePickledNumpyArrays) {
  const std::vector<Vec3f> positions{{1.25f, 0.1f, -3.5f}, {1.25f, 0.1f, -3.5f}, {1.0f, 0.1f, -3.7f}};
  const std::vector<std::array<double, 4>> rotations{yawQuaternion(0.2), yawQuaternion(0.4), yawQuaternion(0.4)};
  ReferenceEpisode e;
  readAgentStates(test::agentStatesNpy(positions, rotations), "x.npy", e);
  ASSERT_EQ(e.poses.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(e.positions[i], positions[i]);  // exact float32
    EXPECT_EQ(e.rotations[i], rotations[i]);
    EXPECT_EQ(e.poses[i].position, positions[i].cast<double>());
  }
  EXPECT_NEAR(e.poses[1].yaw_rad, 0.4, 1e-12);
}

TEST(ReferenceEpisodes, RejectsDamagedAgentStates) {
  const std::vector<Vec3f> one{{0, 0, 0}};
  const std::string good = test::agentStatesNpy(one, {yawQuaternion(0)});
  ReferenceEpisode e;
  auto errorFor = [&](std::string bytes) { return test::errorMessage([&] { readAgentStates(bytes, "x.npy", e); }); };
  // The file with the first `from` replaced by `to`.
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string bytes = good;
    return bytes.replace(bytes.find(from), from.size(), to);
  };
  EXPECT_NE(errorFor(edited("(1,)", "(2,)")).find("the array shape"), std::string::npos);
  EXPECT_NE(errorFor(edited("|O", "<f")).find("1-D object array"), std::string::npos);
  EXPECT_NE(errorFor(edited("f4", "f8")).find("float32"), std::string::npos);
  EXPECT_NE(errorFor(edited("AgentState", "AgentStatX")).find("AgentStatX"), std::string::npos);
  EXPECT_NE(errorFor(good.substr(0, good.size() - 5)).find("truncated"), std::string::npos);
  EXPECT_NE(errorFor("not npy").find("bad magic"), std::string::npos);
  EXPECT_NE(test::errorMessage([&] { readAgentStates(test::agentStatesNpy(one, {{0.5, 0, 0, 0}}), "x.npy", e); }).find("norm"),
            std::string::npos);
}

TEST(ReferenceEpisodes, ReadsAnArchiveOfEpisodeFolders) {
  const fs::path dir = test::tempDir("zip");
  const std::string states = test::agentStatesNpy({{0, 0, 0}, {0, 0, -0.25f}}, {yawQuaternion(0), yawQuaternion(0)});
  test::writeZip(dir / "a.zip", {{"hm3d_iin_val/", ""},
                                 {"hm3d_iin_val/BBB_0000001_chair_12_/", ""},
                                 {"hm3d_iin_val/BBB_0000001_chair_12_/agent_states.npy", states},
                                 {"hm3d_iin_val/AAA_0000000_tv_monitor_3_/agent_states.npy", states},
                                 {"hm3d_iin_val/README.txt", "ignored"}});
  const std::vector<ReferenceEpisode> eps = readReferenceEpisodes(dir / "a.zip");
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].name, "AAA_0000000_tv_monitor_3");  // sorted by folder
  EXPECT_EQ(eps[1].poses.size(), 2u);

  test::writeZip(dir / "bad_name.zip", {{"x/not-an-episode/agent_states.npy", states}});
  EXPECT_NE(test::errorMessage([&] { readReferenceEpisodes(dir / "bad_name.zip"); }).find("member 'x/not-an-episode"),
            std::string::npos);
  test::writeZip(dir / "bad_npy.zip", {{"x/A_0000000_bed_1_/agent_states.npy", "junk"}});
  EXPECT_NE(test::errorMessage([&] { readReferenceEpisodes(dir / "bad_npy.zip"); }).find("bad magic"), std::string::npos);
  test::writeZip(dir / "empty.zip", {{"x/readme", "nothing"}});
  EXPECT_NE(test::errorMessage([&] { readReferenceEpisodes(dir / "empty.zip"); }).find("holds no"), std::string::npos);
  test::writeBytes(dir / "not.zip", "PK but not really");
  EXPECT_NE(test::errorMessage([&] { readReferenceEpisodes(dir / "not.zip"); }).find("not a readable zip"), std::string::npos);
  EXPECT_NE(test::errorMessage([&] { readReferenceEpisodes(dir / "missing.zip"); }).find("does not exist"), std::string::npos);
}

// The paper's own 108 episodes, when this machine has the reference archive.
TEST(ReferenceEpisodes, ReadsThePapersArchive) {
  const auto zip = test::referenceArchive();
  if (!zip) GTEST_SKIP() << "hm3d_iin_val.zip not found (set TANGO_REFERENCE_EPISODES)";
  const std::vector<ReferenceEpisode> eps = readReferenceEpisodes(*zip);
  // 36 HM3D val scenes x 3 episodes; category counts and state counts as the reference ships them.
  ASSERT_EQ(eps.size(), 108u);
  std::map<std::string, int> categories;
  std::set<std::string> scenes;
  std::size_t states = 0, lo = 1000, hi = 0, tilted = 0;
  for (const ReferenceEpisode& e : eps) {
    ++categories[e.category];
    scenes.insert(e.scene);
    states += e.poses.size();
    lo = std::min(lo, e.poses.size());
    hi = std::max(hi, e.poses.size());
    for (std::size_t i = 0; i < e.poses.size(); ++i) {
      // The pose yaw is the heading of the agent's forward axis (-z) under the stored
      // rotation, computed here with Eigen's quaternion instead of yawOfQuaternion.
      const auto& q = e.rotations[i];
      const Vec3d forward = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized() * Vec3d(0, 0, -1);
      ASSERT_NEAR(wrapAngle(e.poses[i].yaw_rad - std::atan2(-forward.x(), -forward.z())), 0.0, 1e-6) << e.name;
      tilted += q[1] != 0.0 || q[3] != 0.0;
      ASSERT_EQ(e.poses[i].position, e.positions[i].cast<double>());
    }
  }
  EXPECT_EQ(scenes.size(), 36u);
  EXPECT_EQ(categories, (std::map<std::string, int>{
                            {"bed", 13}, {"chair", 47}, {"plant", 20}, {"sofa", 11}, {"toilet", 7}, {"tv_monitor", 10}}));
  EXPECT_EQ(states, 7104u);  // 65.8 per episode (docs/reference.md §2.2)
  // Measured: 567 states (25 episodes) are tilted up to ~10 degrees (x, z != 0); the rest pure yaw.
  EXPECT_EQ(tilted, 567u);
  EXPECT_EQ(lo, 26u);
  EXPECT_EQ(hi, 140u);
}

}  // namespace
}  // namespace tango::sim
