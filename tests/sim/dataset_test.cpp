#include "sim/dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <random>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::sim {
namespace {
namespace fs = std::filesystem;

// A consistent synthetic episode (no scene needed for I/O) with awkward doubles.
Episode syntheticEpisode(int poses) {
  Episode e;
  e.id = "house0003_ep01_chair_23";
  e.scene.house_seed = 0xFEDCBA9876543210ull;  // > 2^63: must survive JSON
  e.scene.house.max_rooms = 5;
  e.navmesh.agent_radius_m = 0.18;
  e.seed = 1234567890123ull;
  e.goal_instance_id = 23;
  e.goal_category = "chair";
  e.goal_object_center = Vec3d(1.0 / 3.0, 0.45, -2.0 / 7.0);
  e.teach_camera.width = 32;
  e.teach_camera.height = 24;
  e.robot_camera.hfov_deg = 90.0;
  for (int i = 0; i < poses; ++i) {
    e.teach_poses.push_back({Vec3d(0.1 * i + 1e-17, 0.0312 * i, -std::sqrt(2.0) * i), 0.1 * i - 0.3});
    e.teach_geodesic_m.push_back(std::sqrt(3.0) * (poses - 1 - i));
  }
  e.goal_position = e.teach_poses.back().position;
  e.start_easy = {1, e.teach_geodesic_m[1]};
  e.start_hard = {0, e.teach_geodesic_m[0]};
  e.start_full = {0, e.teach_geodesic_m[0]};
  e.alt_goal = AltGoal{41, "plant", poses - 1, Vec3d(0.5, 0.0, 0.25), 7.125};
  return e;
}

std::vector<Observation> syntheticFrames(const Episode& e) {
  std::mt19937_64 rng(7);
  std::vector<Observation> frames;
  for (std::size_t i = 0; i < e.teach_poses.size(); ++i) {
    Observation f;
    f.rgb = cv::Mat(e.teach_camera.height, e.teach_camera.width, CV_8UC3);
    cv::randu(f.rgb, 0, 256);
    cv::Mat d(e.teach_camera.height, e.teach_camera.width, CV_32FC1);
    cv::randu(d, 0.0, 12.0);
    d.at<float>(0, 0) = 0.0f;  // no hit
    f.depth = quantizeDepth(d);
    f.instances = cv::Mat(e.teach_camera.height, e.teach_camera.width, CV_32SC1);
    cv::randu(f.instances, 0, 65536);
    frames.push_back(f);
  }
  return frames;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() &&
         std::equal(a.datastart, a.dataend, b.datastart, b.dataend);
}

void expectSameEpisode(const Episode& a, const Episode& b) {
  EXPECT_EQ(episodeToJson(a).dump(), episodeToJson(b).dump());
  ASSERT_EQ(a.teach_poses.size(), b.teach_poses.size());
  for (std::size_t i = 0; i < a.teach_poses.size(); ++i) {
    EXPECT_EQ(a.teach_poses[i].position, b.teach_poses[i].position);  // bit-exact doubles
    EXPECT_EQ(a.teach_poses[i].yaw_rad, b.teach_poses[i].yaw_rad);
  }
  EXPECT_EQ(a.scene.house_seed, b.scene.house_seed);
  EXPECT_EQ(a.goal_object_center, b.goal_object_center);
  EXPECT_EQ(a.scene.house.max_rooms, b.scene.house.max_rooms);
  EXPECT_EQ(a.navmesh.agent_radius_m, b.navmesh.agent_radius_m);
  EXPECT_EQ(a.robot_camera.hfov_deg, b.robot_camera.hfov_deg);
  ASSERT_TRUE(b.alt_goal.has_value());
  EXPECT_EQ(a.alt_goal->position, b.alt_goal->position);
}

TEST(Dataset, EpisodeRoundTripIsBitExact) {
  const fs::path dir = test::tempDir("ds") / "ep";
  const Episode e = syntheticEpisode(6);
  const auto frames = syntheticFrames(e);
  saveEpisode(dir, e, frames);
  const EpisodeFolder loaded = loadEpisodeFolder(dir);
  expectSameEpisode(e, loaded.episode);
  ASSERT_EQ(loaded.frames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_TRUE(same(frames[i].rgb, loaded.frames[i].rgb)) << i;
    EXPECT_TRUE(same(frames[i].depth, loaded.frames[i].depth)) << i;
    EXPECT_TRUE(same(frames[i].instances, loaded.frames[i].instances)) << i;
  }
  // Saving what was loaded reproduces every file byte for byte.
  const fs::path again = dir.parent_path() / "again";
  saveEpisode(again, loaded.episode, loaded.frames);
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    if (!f.is_regular_file()) continue;
    const fs::path rel = fs::relative(f.path(), dir);
    EXPECT_EQ(test::readBytes(f.path()), test::readBytes(again / rel)) << rel;
  }
  EXPECT_TRUE(fs::is_regular_file(dir / "images" / "00005.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "instances" / "00005.png"));
}

TEST(Dataset, EpisodeWithoutAltGoalRoundTrips) {
  const fs::path dir = test::tempDir("ds") / "ep";
  Episode e = syntheticEpisode(2);
  e.alt_goal.reset();
  e.scene.kind = SceneRef::Kind::kMesh;
  e.scene.mesh_path = "/data/house.glb";
  saveEpisode(dir, e, syntheticFrames(e));
  const Episode b = loadEpisode(dir);
  EXPECT_FALSE(b.alt_goal.has_value());
  EXPECT_EQ(b.scene.kind, SceneRef::Kind::kMesh);
  EXPECT_EQ(b.scene.mesh_path, "/data/house.glb");
}

TEST(Dataset, QuantizedDepthIsMillimetres) {
  cv::Mat d(1, 4, CV_32FC1);
  d.at<float>(0) = 0.0f;
  d.at<float>(1) = 1.2344f;
  d.at<float>(2) = 1.2346f;
  d.at<float>(3) = 100.0f;  // clamps to 65.535 m
  const cv::Mat q = quantizeDepth(d);
  EXPECT_EQ(q.at<float>(0), 0.0f);
  EXPECT_NEAR(q.at<float>(1), 1.234, 1e-6);
  EXPECT_NEAR(q.at<float>(2), 1.235, 1e-6);
  EXPECT_NEAR(q.at<float>(3), 65.535, 1e-4);
  EXPECT_TRUE(same(quantizeDepth(q), q));  // idempotent
  EXPECT_THROW(quantizeDepth(cv::Mat(2, 2, CV_8UC1)), Error);
}

// Expects loadEpisodeFolder(dir) to throw a tango::Error whose message contains `needle`.
void expectLoadError(const fs::path& dir, const std::string& needle) {
  try {
    loadEpisodeFolder(dir);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

class DamagedEpisode : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir("damaged") / "ep";
    episode_ = syntheticEpisode(4);
    saveEpisode(dir_, episode_, syntheticFrames(episode_));
    json_ = test::readBytes(dir_ / "episode.json");
  }
  void editJson(const std::function<void(nlohmann::json&)>& edit) {
    auto j = nlohmann::json::parse(json_);
    edit(j);
    test::writeBytes(dir_ / "episode.json", j.dump());
  }
  fs::path dir_;
  Episode episode_;
  std::string json_;
};

TEST_F(DamagedEpisode, MissingImage) {
  fs::remove(dir_ / "images" / "00002.png");
  expectLoadError(dir_, "images/ has 3 PNG files, expected 4");
}

TEST_F(DamagedEpisode, RenamedImage) {
  fs::rename(dir_ / "depth" / "00003.png", dir_ / "depth" / "00009.png");
  expectLoadError(dir_, "00003.png' does not exist");
}

TEST_F(DamagedEpisode, ExtraImage) {
  fs::copy_file(dir_ / "instances" / "00000.png", dir_ / "instances" / "00004.png");
  expectLoadError(dir_, "instances/ has 5 PNG files, expected 4");
}

TEST_F(DamagedEpisode, CorruptImage) {
  test::writeBytes(dir_ / "images" / "00001.png", "\x89PNG not really");
  expectLoadError(dir_, "00001.png");
}

TEST_F(DamagedEpisode, WrongImageSizeOrType) {
  cv::Mat small(8, 8, CV_16UC1, cv::Scalar(5));
  writeImageAtomic(dir_ / "depth" / "00001.png", small);
  expectLoadError(dir_, "8x8 pixels, expected the teach camera's 32x24");
  cv::Mat rgb8(24, 32, CV_8UC3, cv::Scalar(1, 2, 3));
  writeImageAtomic(dir_ / "depth" / "00001.png", rgb8);
  expectLoadError(dir_, "expected 16-bit single channel");
}

TEST_F(DamagedEpisode, TruncatedJson) {
  test::writeBytes(dir_ / "episode.json", json_.substr(0, json_.size() / 2));
  expectLoadError(dir_, "not valid JSON");
}

TEST_F(DamagedEpisode, MissingJson) {
  fs::remove(dir_ / "episode.json");
  expectLoadError(dir_, "missing episode.json");
}

TEST_F(DamagedEpisode, WrongVersionAndFormat) {
  editJson([](auto& j) { j["version"] = 1; });
  expectLoadError(dir_, "version = 1: expected 2 to 3");
  editJson([](auto& j) { j["format"] = "habitat"; });
  expectLoadError(dir_, "format = 'habitat': expected 'tango-episode'");
}

TEST_F(DamagedEpisode, Version2EpisodesStillLoadAndHm3dNeedsItsPaths) {
  // Version 2 had no semantic paths and no kind "hm3d".
  editJson([](auto& j) {
    j["version"] = 2;
    j["scene"].erase("semantic_mesh_path");
    j["scene"].erase("semantic_table_path");
  });
  EXPECT_EQ(loadEpisode(dir_).scene.kind, SceneRef::Kind::kHouse);
  editJson([](auto& j) {
    j["version"] = 2;
    j["scene"]["kind"] = "hm3d";
  });
  expectLoadError(dir_, "scene.kind = 'hm3d'");
  editJson([](auto& j) {
    j["scene"]["kind"] = "hm3d";
    j["scene"]["semantic_mesh_path"] = "x.semantic.glb";
    j["scene"]["semantic_table_path"] = "";
  });
  expectLoadError(dir_, "needs mesh_path, semantic_mesh_path and semantic_table_path");
}

TEST_F(DamagedEpisode, MismatchedCounts) {
  editJson([](auto& j) { j["teach"]["geodesic_to_goal_m"].erase(0); });
  expectLoadError(dir_, "3 geodesic distances for 4 teach poses");
}

TEST_F(DamagedEpisode, BadValues) {
  editJson([](auto& j) { j["teach"]["poses"][1]["yaw_rad"] = nullptr; });  // NaN is written as null
  expectLoadError(dir_, "'teach.poses[1].yaw_rad' = null: expected a finite number");
  editJson([](auto& j) { j["starts"]["easy"]["index"] = 7; });
  expectLoadError(dir_, "easy start index 7: expected in [0, 3]");
  editJson([](auto& j) { j["goal"].erase("instance_id"); });
  expectLoadError(dir_, "missing key 'goal.instance_id'");
  editJson([](auto& j) { j["teach"]["camera"]["width"] = -4; });
  expectLoadError(dir_, "teach.camera.width = -4");
  editJson([](auto& j) { j["teach"]["camera"]["lens"] = 1; });
  expectLoadError(dir_, "unknown key");
  editJson([](auto& j) { j["goal"]["position"] = {1.0, 2.0}; });
  expectLoadError(dir_, "goal.position");
  editJson([](auto& j) { j["scene"]["fingerprint"] = "12ab"; });
  expectLoadError(dir_, "scene.fingerprint = '12ab': expected 16 lower-case hex digits");
  editJson([](auto& j) { j["scene"].erase("fingerprint"); });
  expectLoadError(dir_, "missing key 'scene.fingerprint'");
}

// Before: `camera: {}` loaded as the default camera, goal instance -1 as 4294967295,
// version true as 1, and an id of "../../../x" named a folder outside eval's --out.
TEST_F(DamagedEpisode, IncompleteCamerasWrongTypesAndPathLikeIdsAreErrors) {
  editJson([](auto& j) { j["robot_camera"] = nlohmann::json::object(); });
  expectLoadError(dir_, "missing key 'robot_camera.hfov_deg'");
  editJson([](auto& j) { j["teach"]["camera"].erase("width"); });
  expectLoadError(dir_, "missing key 'teach.camera.width'");
  editJson([](auto& j) { j["id"] = "../../../x"; });
  expectLoadError(dir_, "episode id '../../../x': expected a plain name");
  editJson([](auto& j) { j["goal"]["instance_id"] = -1; });
  expectLoadError(dir_, "'goal.instance_id' = -1: expected an unsigned integer");
  editJson([](auto& j) { j["version"] = true; });
  expectLoadError(dir_, "'version' = true: expected an integer");
  fs::remove(dir_ / "episode.json");
  fs::create_symlink("/dev/zero", dir_ / "episode.json");
  expectLoadError(dir_, "not a regular file");
}

TEST(Dataset, SaveRejectsInconsistentFrames) {
  const fs::path dir = test::tempDir("ds_bad") / "ep";
  const Episode e = syntheticEpisode(3);
  auto frames = syntheticFrames(e);
  frames.pop_back();
  EXPECT_THROW(saveEpisode(dir, e, frames), Error);
  frames = syntheticFrames(e);
  frames[1].instances.at<int>(0, 0) = 70000;  // does not fit 16 bits
  EXPECT_THROW(saveEpisode(dir, e, frames), Error);
  frames = syntheticFrames(e);
  frames[2].depth.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(saveEpisode(dir, e, frames), Error);
  frames = syntheticFrames(e);
  frames[0].rgb = cv::Mat(10, 10, CV_8UC3);
  EXPECT_THROW(saveEpisode(dir, e, frames), Error);
  EXPECT_FALSE(fs::exists(dir));  // nothing half-written
  Episode bad = e;
  bad.goal_position.x() += 1.0;  // goal must be the last teach pose
  EXPECT_THROW(saveEpisode(dir, bad, syntheticFrames(e)), Error);
}

TEST(Dataset, IndexRoundTripAndErrors) {
  const fs::path dir = test::tempDir("index");
  DatasetIndex index;
  index.seed = 99;
  index.houses = 2;
  index.episodes_per_scene = 1;
  index.house_seeds = {5, 0xFFFFFFFFFFFFFFFFull};
  index.skipped_house_seeds = {6};
  index.episodes = {"a", "b"};
  index.config_json = R"({"episode":{"max_steps":500}})";
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  saveDatasetIndex(dir, index);
  const DatasetIndex back = loadDatasetIndex(dir);
  EXPECT_EQ(back.house_seeds, index.house_seeds);
  EXPECT_EQ(back.skipped_house_seeds, index.skipped_house_seeds);
  EXPECT_EQ(back.episodes, index.episodes);
  EXPECT_EQ(nlohmann::json::parse(back.config_json), nlohmann::json::parse(index.config_json));
  fs::remove_all(dir / "b");
  EXPECT_THROW(loadDatasetIndex(dir), Error);
  EXPECT_THROW(loadDatasetIndex(dir / "nowhere"), Error);
  test::writeBytes(dir / "dataset.json", "{\"format\": \"tango-dataset\", \"version\": 1");
  EXPECT_THROW(loadDatasetIndex(dir), Error);
}

TEST(Dataset, SceneIndexRoundTripAndVersion1) {
  const fs::path dir = test::tempDir("scenes");
  fs::create_directories(dir / "TEEsavR23oF_ep00_chair_4");
  DatasetIndex index;
  index.kind = "reference";
  index.source = "hm3d_iin_val.zip";
  index.scenes_root = "../hm3d/val";
  index.scenes = {{"TEEsavR23oF", 0xFFFFFFFFFFFFFFFFull, 1}};
  index.skipped_scenes = {{"6s7QHgap2fW", "not found under the scene paths"}};
  index.skipped_episodes = {{"6s7QHgap2fW_0000000_tv_monitor_34", "scene '6s7QHgap2fW' not found"}};
  index.episodes = {"TEEsavR23oF_ep00_chair_4"};
  saveDatasetIndex(dir, index);
  const DatasetIndex back = loadDatasetIndex(dir);
  EXPECT_EQ(back.kind, "reference");
  EXPECT_EQ(back.source, index.source);
  ASSERT_EQ(back.scenes.size(), 1u);
  EXPECT_EQ(back.scenes[0].fingerprint, index.scenes[0].fingerprint);
  EXPECT_EQ(back.scenes[0].episodes, 1);
  ASSERT_EQ(back.skipped_episodes.size(), 1u);
  EXPECT_EQ(back.skipped_episodes[0].reason, index.skipped_episodes[0].reason);
  // The scenes root is relative to the dataset folder; an explicit root wins.
  EXPECT_EQ(datasetScenesRoot(dir, back), (dir / "../hm3d/val").lexically_normal());
  EXPECT_EQ(datasetScenesRoot(dir, back, dir), dir);
  EXPECT_THROW(datasetScenesRoot(dir, back, dir / "nowhere"), Error);
  EXPECT_EQ(datasetScenesRoot(dir, DatasetIndex{}), fs::path());

  // A version-1 index (houses only, episodes_per_house) still loads.
  test::writeBytes(dir / "dataset.json",
                   R"({"format": "tango-dataset", "version": 1, "seed": 3, "houses": 1, "episodes_per_house": 2,)"
                   R"( "house_seeds": [7], "skipped_house_seeds": [], "episodes": ["TEEsavR23oF_ep00_chair_4"],)"
                   R"( "config": {}})");
  const DatasetIndex v1 = loadDatasetIndex(dir);
  EXPECT_EQ(v1.kind, "houses");
  EXPECT_EQ(v1.episodes_per_scene, 2);
  EXPECT_TRUE(v1.scenes_root.empty());
  test::writeBytes(dir / "dataset.json", R"({"format": "tango-dataset", "version": 3})");
  EXPECT_THROW(loadDatasetIndex(dir), Error);
}

TEST(Dataset, SceneRefsResolveRelativePathsOnly) {
  SceneRef ref;
  ref.kind = SceneRef::Kind::kHm3d;
  ref.mesh_path = "val/00800-TEEsavR23oF/TEEsavR23oF.glb";
  ref.semantic_mesh_path = "/abs/TEEsavR23oF.semantic.glb";
  ref.semantic_table_path = "val/00800-TEEsavR23oF/../00800-TEEsavR23oF/TEEsavR23oF.semantic.txt";
  const SceneRef r = ref.resolvedAgainst("/data/hm3d");
  EXPECT_EQ(r.mesh_path, "/data/hm3d/val/00800-TEEsavR23oF/TEEsavR23oF.glb");
  EXPECT_EQ(r.semantic_mesh_path, "/abs/TEEsavR23oF.semantic.glb");
  EXPECT_EQ(r.semantic_table_path, "/data/hm3d/val/00800-TEEsavR23oF/TEEsavR23oF.semantic.txt");
  EXPECT_EQ(ref.resolvedAgainst("").mesh_path, ref.mesh_path);
  EXPECT_EQ(r.describe(), "HM3D scene '/data/hm3d/val/00800-TEEsavR23oF/TEEsavR23oF.glb'");
}

}  // namespace
}  // namespace tango::sim
