#include "sim/scene_dataset_maker.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "sim/hm3d_fixtures.hpp"
#include "sim/house_generator.hpp"
#include "sim/renderer.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

// scenes/val/00800-ABCDEFGHIJK (house 4 as HM3D), a Basis-only HM3D scene and an OBJ with
// no goal object; a dataset of two episodes per scene made from them.
class SceneDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::processFixtureDir("SceneDataset");
    house_ = generateHouse(4);
    test::writeSceneAsHm3d(house_, root_ / "scenes/val/00800-ABCDEFGHIJK", "ABCDEFGHIJK");
    fs::create_directories(root_ / "scenes/val/00801-BASISBASISB");
    fs::create_directories(root_ / "scenes/own");
    test::GlbMesh quad{"q", {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}}, {{0, 0}, {0, 1}, {1, 1}}, {}, {0, 1, 2}, 0};
    test::writeGlb(root_ / "scenes/val/00801-BASISBASISB/BASISBASISB.basis.glb", {quad}, {{"x", "image/ktx2"}},
                   {"KHR_texture_basisu"});
    test::writeBytes(root_ / "scenes/own/bare_floor.obj", "o floor\nv 0 0 0\nv 0 0 9\nv 9 0 9\nv 9 0 0\nf 1 2 3 4\n");
    DatasetConfig config;
    config.episodes_per_house = 2;
    config.seed = 3;
    index_ = makeSceneDataset(root_ / "ds", findScenes({root_ / "scenes"}), root_ / "scenes", config);
  }
  static fs::path root_;
  static Scene house_;
  static DatasetIndex index_;
};
fs::path SceneDataset::root_;
Scene SceneDataset::house_;
DatasetIndex SceneDataset::index_;

TEST_F(SceneDataset, SkipsScenesThatCannotHostEpisodesByName) {
  EXPECT_EQ(index_.kind, "scenes");
  ASSERT_EQ(index_.scenes.size(), 1u);
  EXPECT_EQ(index_.scenes[0].name, "ABCDEFGHIJK");
  EXPECT_EQ(index_.scenes[0].episodes, 2);
  ASSERT_EQ(index_.skipped_scenes.size(), 2u);
  EXPECT_EQ(index_.skipped_scenes[0].name, "BASISBASISB");
  EXPECT_NE(index_.skipped_scenes[0].reason.find("Basis Universal"), std::string::npos);
  EXPECT_EQ(index_.skipped_scenes[1].name, "bare_floor");
  EXPECT_NE(index_.skipped_scenes[1].reason.find("no instance of a goal category"), std::string::npos);
  EXPECT_EQ(loadDatasetIndex(root_ / "ds").skipped_scenes.size(), 2u);  // on disk too
}

TEST_F(SceneDataset, EpisodesStoreRelativePathsFingerprintsAndSemanticIds) {
  ASSERT_EQ(index_.episodes.size(), 2u);
  EXPECT_EQ(index_.scenes_root, "../scenes");
  std::set<int> table_ids{0};
  for (const auto& inst : house_.instances) table_ids.insert(static_cast<int>(inst.id));
  const Renderer own(house_);
  for (const std::string& name : index_.episodes) {
    EXPECT_EQ(name.rfind("ABCDEFGHIJK_ep", 0), 0u) << name;
    const EpisodeFolder folder = loadEpisodeFolder(root_ / "ds" / name);
    const Episode& e = folder.episode;
    EXPECT_EQ(e.scene.kind, SceneRef::Kind::kHm3d);
    EXPECT_EQ(e.scene.mesh_path, "val/00800-ABCDEFGHIJK/ABCDEFGHIJK.glb");
    EXPECT_EQ(e.scene.semantic_table_path, "val/00800-ABCDEFGHIJK/ABCDEFGHIJK.semantic.txt");
    EXPECT_EQ(e.scene.fingerprint, index_.scenes[0].fingerprint);
    EXPECT_NE(e.scene.fingerprint, 0u);
    // The teach images' instance ids are the semantic table's, and the goal is in the last one.
    int agree = 0, both = 0;
    for (std::size_t i = 0; i < folder.frames.size(); ++i) {
      const cv::Mat& ids = folder.frames[i].instances;
      const Observation truth = own.render(e.teach_poses[i], e.teach_camera);
      for (int r = 0; r < ids.rows; ++r)
        for (int c = 0; c < ids.cols; ++c) {
          const int id = ids.at<int>(r, c), t = truth.instances.at<int>(r, c);
          ASSERT_TRUE(table_ids.count(id)) << id;
          both += id > 0 && t > 0;
          agree += id > 0 && id == t;
        }
    }
    EXPECT_GT(agree, 0.98 * both) << name;
    EXPECT_GT(cv::countNonZero(folder.frames.back().instances == static_cast<int>(e.goal_instance_id)), 0);
  }
}

TEST_F(SceneDataset, DatasetAndScenesMoveTogetherOrApart) {
  const fs::path moved = test::tempDir("moved");
  fs::create_directories(moved / "data");
  fs::copy(root_ / "ds", moved / "data" / "ds", fs::copy_options::recursive);
  fs::copy(root_ / "scenes", moved / "data" / "scenes", fs::copy_options::recursive);
  const fs::path ds = moved / "data" / "ds";
  const DatasetIndex index = loadDatasetIndex(ds);
  const fs::path root = datasetScenesRoot(ds, index);
  EXPECT_EQ(root, (moved / "data" / "scenes").lexically_normal());
  const Episode e = loadDatasetEpisode(ds, index.episodes[0], root);
  EXPECT_EQ(loadScene(e.scene).fingerprint(), e.scene.fingerprint);  // the moved files, checked
  // Scenes elsewhere: the stored root misses them (an error naming the path), an explicit root finds them.
  fs::rename(moved / "data" / "scenes", moved / "elsewhere");
  const Episode lost = loadDatasetEpisode(ds, index.episodes[0], datasetScenesRoot(ds, index));
  try {
    loadScene(lost.scene);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("ABCDEFGHIJK"), std::string::npos) << err.what();
  }
  const Episode found = loadDatasetEpisode(ds, index.episodes[0], datasetScenesRoot(ds, index, moved / "elsewhere"));
  EXPECT_EQ(loadScene(found.scene).fingerprint(), e.scene.fingerprint);
  EXPECT_EQ(loadEpisodeInDataset(ds / index.episodes[0]).scene.mesh_path,
            (moved / "data/scenes/val/00800-ABCDEFGHIJK/ABCDEFGHIJK.glb").lexically_normal().string());
}

TEST(SceneDatasetMaker, RejectsBadInput) {
  const fs::path dir = test::tempDir("bad");
  fs::create_directories(dir / "s");
  test::writeBytes(dir / "s/room.obj", "o floor\nv 0 0 0\nv 0 0 9\nv 9 0 9\nf 1 2 3\n");
  const auto scenes = findScenes({dir / "s"});
  DatasetConfig config;
  try {
    makeSceneDataset(dir / "out", scenes, dir / "s", config);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none of the 1 scenes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'room'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "dataset.json"));  // nothing half-written
  EXPECT_THROW(makeSceneDataset(dir / "out", scenes, dir / "s" / "sub", config), Error);  // root below the files
  EXPECT_THROW(makeSceneDataset(dir / "out", {}, dir / "s", config), Error);
  config.episodes_per_house = 0;
  EXPECT_THROW(makeSceneDataset(dir / "out", scenes, dir / "s", config), Error);
}

}  // namespace
}  // namespace tango::sim
