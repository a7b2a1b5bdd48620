#include "sim/habitat_episodes.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

void writeGzip(const fs::path& path, const std::string& text) {
  gzFile gz = gzopen(path.c_str(), "wb");
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
}

TEST(HabitatEpisodes, ReadsPointNavInstanceImageNavAndObjectNavEpisodes) {
  const fs::path dir = test::tempDir("read");
  // start_rotation [x, y, z, w] of a 90 degree left turn: yaw pi/2.
  const double s = std::sqrt(0.5);
  const std::string text = fmt::format(R"({{
    "episodes": [
      {{"episode_id": 7, "scene_id": "hm3d/val/00800-TEEsavR23oF/TEEsavR23oF.basis.glb",
        "start_position": [1, 0.1, 2], "start_rotation": [0, {0}, 0, {0}],
        "goals": [{{"position": [3, 0.1, 4], "radius": 0.2}}]}},
      {{"episode_id": "12", "scene_id": "TEEsavR23oF.glb", "start_position": [0, 0, 0], "start_rotation": [0, 0, 0, 1],
        "goal_object_id": "42", "object_category": "chair"}},
      {{"episode_id": "13", "scene_id": "data/x/TEEsavR23oF.glb", "start_position": [0, 0, 0],
        "start_rotation": [0, 0, 0, 1], "object_category": "bed"}}
    ],
    "goals": {{"TEEsavR23oF.glb_42": {{"position": [5, 0.5, 5], "object_id": 42,
               "view_points": [{{"agent_state": {{"position": [4, 0, 5]}}}}, {{"agent_state": {{"position": [6, 0, 5]}}}}]}}}},
    "goals_by_category": {{"TEEsavR23oF.glb_bed": [{{"position": [9, 0.4, 9], "object_id": "7"}}]}}
  }})",
                                       s);
  writeGzip(dir / "val.json.gz", text);
  const std::vector<HabitatEpisode> eps = readHabitatEpisodes(dir / "val.json.gz");
  ASSERT_EQ(eps.size(), 3u);
  EXPECT_EQ(eps[0].id, "TEEsavR23oF_7");
  EXPECT_EQ(eps[0].scene, "TEEsavR23oF");
  EXPECT_EQ(eps[0].start_position, Vec3d(1, 0.1, 2));
  EXPECT_NEAR(eps[0].start_yaw_rad, std::acos(-1.0) / 2, 1e-9);
  ASSERT_EQ(eps[0].goals.size(), 1u);
  EXPECT_FALSE(eps[0].goals[0].object_id.has_value());
  ASSERT_EQ(eps[1].goals.size(), 1u);  // from the top-level goals, by goal_object_id
  EXPECT_EQ(eps[1].goals[0].object_id, 42u);
  EXPECT_EQ(eps[1].goals[0].view_points.size(), 2u);
  EXPECT_EQ(eps[1].category, "chair");
  ASSERT_EQ(eps[2].goals.size(), 1u);  // from goals_by_category
  EXPECT_EQ(eps[2].goals[0].object_id, 7u);
  // Plain JSON reads too.
  test::writeBytes(dir / "plain.json", text);
  EXPECT_EQ(readHabitatEpisodes(dir / "plain.json").size(), 3u);
}

TEST(HabitatEpisodes, RejectsBadFiles) {
  const fs::path dir = test::tempDir("bad");
  auto errorFor = [&](const std::string& text) {
    writeGzip(dir / "e.json.gz", text);
    return test::errorMessage([&] { readHabitatEpisodes(dir / "e.json.gz"); });
  };
  EXPECT_NE(test::errorMessage([&] { readHabitatEpisodes(dir / "missing.json.gz"); }).find("does not exist"), std::string::npos);
  EXPECT_NE(errorFor("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorFor(R"({"episodes": []})").find("lists no episodes"), std::string::npos);
  EXPECT_NE(errorFor(R"({"x": 1})").find("missing key 'episodes'"), std::string::npos);
  const std::string base = R"({"episode_id": 1, "scene_id": "a/S.glb", "start_position": [0, 0, 0], )";
  EXPECT_NE(errorFor(R"({"episodes": [)" + base + R"("start_rotation": [0, 0, 1]}]})").find("[x, y, z, w]"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"episodes": [)" + base + R"("start_rotation": [0, 0, 0, 1]}]})").find("has no goal"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"episodes": [)" + base +
                     R"("start_rotation": [0, 0, 0, 1], "goals": [{"position": [0, "x", 0]}]}]})")
                .find("episodes[0].goals[0].position"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"episodes": [)" + base + R"("start_rotation": [0, 0, 0, 3], "goals": []}]})").find("norm"),
            std::string::npos);
  test::writeBytes(dir / "trunc.json.gz", std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03garbage", 18));
  EXPECT_NE(test::errorMessage([&] { readHabitatEpisodes(dir / "trunc.json.gz"); }).find("trunc.json.gz"), std::string::npos);
}

}  // namespace
}  // namespace tango::sim
