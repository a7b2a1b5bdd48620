#include "sim/episode_import.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

#include "core/error.hpp"
#include "sim/dataset.hpp"
#include "sim/hm3d_fixtures.hpp"
#include "sim/house_generator.hpp"
#include "sim/reference_fixtures.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

std::array<double, 4> yawQuaternion(double yaw) { return {std::cos(yaw / 2), 0.0, std::sin(yaw / 2), 0.0}; }

// House 4 as the HM3D scene ABCDEFGHIJK and an episode generated in it, written in the
// reference's format (float32 positions, quaternions) as if the reference had recorded it.
class EpisodeImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::processFixtureDir("EpisodeImport");
    const Scene house = generateHouse(4);
    test::writeSceneAsHm3d(house, root_ / "hm3d/val/00800-ABCDEFGHIJK", "ABCDEFGHIJK");
    const NavMesh navmesh = NavMesh::build(house, NavMeshConfig{});
    const Renderer renderer(house);
    generated_ = generateEpisodes({house, navmesh, renderer, SceneRef{}, "x"}, 1, 5, EpisodeConfig{})[0];
    std::vector<Vec3f> positions;
    std::vector<std::array<double, 4>> rotations;
    for (const Pose& p : generated_.teach_poses) {
      positions.push_back(p.position.cast<float>());
      rotations.push_back(yawQuaternion(p.yaw_rad));
    }
    folder_ = fmt::format("ABCDEFGHIJK_0000000_{}_{}_", generated_.goal_category, generated_.goal_instance_id);
    test::writeZip(root_ / "ref.zip", {{"hm3d_iin_val/" + folder_ + "/agent_states.npy",
                                        test::agentStatesNpy(positions, rotations)},
                                       {"hm3d_iin_val/MISSINGSCEN_0000000_chair_5_/agent_states.npy",
                                        test::agentStatesNpy({{0, 0, 0}}, {yawQuaternion(0)})}});
  }
  static fs::path root_;
  static Episode generated_;
  static std::string folder_;
};
fs::path EpisodeImport::root_;
Episode EpisodeImport::generated_;
std::string EpisodeImport::folder_;

TEST_F(EpisodeImport, ReferenceEpisodesKeepTheirPosesAndSkipMissingScenes) {
  const DatasetConfig config;
  const ImportSource source = importSourceFromFile(root_ / "ref.zip", config.episode);
  EXPECT_EQ(source.kind, "reference");
  ASSERT_EQ(source.items.size(), 2u);
  const DatasetIndex index = importEpisodes(root_ / "ref_ds", source.kind, "ref.zip", source.items,
                                            findScenes({root_ / "hm3d"}), root_ / "hm3d", config);
  ASSERT_EQ(index.episodes.size(), 1u);
  EXPECT_EQ(index.episodes[0], folder_.substr(0, folder_.size() - 1));
  ASSERT_EQ(index.skipped_scenes.size(), 1u);
  EXPECT_EQ(index.skipped_scenes[0].name, "MISSINGSCEN");
  EXPECT_NE(index.skipped_scenes[0].reason.find("MISSINGSCEN_0000000_chair_5"), std::string::npos);
  ASSERT_EQ(index.skipped_episodes.size(), 1u);
  EXPECT_EQ(index.source, "ref.zip");

  const EpisodeFolder f = loadEpisodeFolder(root_ / "ref_ds" / index.episodes[0]);
  const Episode& e = f.episode;
  ASSERT_EQ(e.teach_poses.size(), generated_.teach_poses.size());
  for (std::size_t i = 0; i < e.teach_poses.size(); ++i) {
    // Exactly the stored float32 positions; the yaw of each quaternion.
    EXPECT_EQ(e.teach_poses[i].position, generated_.teach_poses[i].position.cast<float>().cast<double>());
    EXPECT_NEAR(wrapAngle(e.teach_poses[i].yaw_rad - generated_.teach_poses[i].yaw_rad), 0.0, 1e-12);
    // Geodesics re-measured on the scene's navmesh (float32 poses: within a few mm of the generator's).
    EXPECT_NEAR(e.teach_geodesic_m[i], generated_.teach_geodesic_m[i], 0.05) << i;
  }
  EXPECT_EQ(e.goal_instance_id, generated_.goal_instance_id);
  EXPECT_EQ(e.goal_category, generated_.goal_category);
  EXPECT_EQ(e.scene.kind, SceneRef::Kind::kHm3d);
  EXPECT_EQ(e.start_full.index, 0);
  EXPECT_EQ(e.start_easy.index, closestStartIndex(e.teach_geodesic_m, 3.0));
  EXPECT_EQ(e.start_hard.index, closestStartIndex(e.teach_geodesic_m, 5.0));
  EXPECT_EQ(f.frames.size(), e.teach_poses.size());
  EXPECT_GT(cv::countNonZero(f.frames.back().instances == static_cast<int>(e.goal_instance_id)), 0);
}

TEST_F(EpisodeImport, HabitatEpisodesGetAShortestPathTeachRun) {
  // Start at the generated teach start, facing away; the goal object with a view point at the teach end.
  const Pose& start = generated_.teach_poses.front();
  const Vec3d& end = generated_.teach_poses.back().position;
  const Vec3d& c = generated_.goal_object_center;
  const double yaw = start.yaw_rad + 2.5;
  const std::string text = fmt::format(
      R"({{"episodes": [{{"episode_id": "3", "scene_id": "hm3d/val/00800-ABCDEFGHIJK/ABCDEFGHIJK.basis.glb",)"
      R"( "start_position": [{}, {}, {}], "start_rotation": [0, {}, 0, {}],)"
      R"( "goals": [{{"position": [{}, {}, {}], "object_id": {}, "view_points": [{{"agent_state": {{"position": [{}, {}, {}]}}}}]}}]}},)"
      R"( {{"episode_id": "4", "scene_id": "elsewhere/OTHERSCENE.glb", "start_position": [0, 0, 0],)"
      R"( "start_rotation": [0, 0, 0, 1], "goals": [{{"position": [1, 0, 1]}}]}}]}})",
      start.position.x(), start.position.y(), start.position.z(), std::sin(yaw / 2), std::cos(yaw / 2), c.x(), c.y(),
      c.z(), generated_.goal_instance_id, end.x(), end.y(), end.z());
  gzFile gz = gzopen((root_ / "val.json.gz").c_str(), "wb");
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
  const DatasetConfig config;
  const ImportSource source = importSourceFromFile(root_ / "val.json.gz", config.episode);
  EXPECT_EQ(source.kind, "habitat");
  const DatasetIndex index = importEpisodes(root_ / "hab_ds", source.kind, "val.json.gz", source.items,
                                            findScenes({root_ / "hm3d"}), root_ / "hm3d", config);
  ASSERT_EQ(index.episodes.size(), 1u);
  EXPECT_EQ(index.episodes[0], "ABCDEFGHIJK_3");
  EXPECT_EQ(index.skipped_scenes.at(0).name, "OTHERSCENE");
  const Episode e = loadEpisode(root_ / "hab_ds" / index.episodes[0]);
  EXPECT_NEAR((e.teach_poses.front().position - start.position).norm(), 0.0, 0.25);  // snapped start
  EXPECT_NEAR(wrapAngle(e.teach_poses.front().yaw_rad - yaw), 0.0, 1e-9);         // the agent's own heading
  EXPECT_LT((e.goal_position - end).norm(), 0.3);  // ends at the view point
  EXPECT_EQ(e.goal_instance_id, generated_.goal_instance_id);
  EXPECT_EQ(e.goal_category, generated_.goal_category);  // no object_category: the scene's
  for (std::size_t i = 1; i < e.teach_poses.size(); ++i) {
    const Vec3d d = e.teach_poses[i].position - e.teach_poses[i - 1].position;
    EXPECT_LE(std::hypot(d.x(), d.z()), 0.4);  // the reference's longest step is 0.39 m
  }
}

TEST_F(EpisodeImport, FailsWhenNothingCanBeMade) {
  const DatasetConfig config;
  const ImportSource source = importSourceFromFile(root_ / "ref.zip", config.episode);
  fs::create_directories(root_ / "other");
  test::writeBytes(root_ / "other/ZZZ.obj", "o floor\nv 0 0 0\nv 0 0 1\nv 1 0 1\nf 1 2 3\n");
  try {
    importEpisodes(root_ / "none_ds", source.kind, "ref.zip", source.items, findScenes({root_ / "other"}),
                   root_ / "other", config);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none of the 2 episodes"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "none_ds" / "dataset.json"));
  EXPECT_THROW(importSourceFromFile(root_ / "missing.zip", config.episode), Error);
}

}  // namespace
}  // namespace tango::sim
