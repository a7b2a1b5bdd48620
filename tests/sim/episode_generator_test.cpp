#include "sim/episode_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/core.hpp>
#include <set>

#include "core/error.hpp"
#include "sim/dataset.hpp"
#include "sim/episode_fixtures.hpp"

namespace tango::sim {
namespace {

struct World {
  explicit World(Scene s) : scene(std::move(s)), navmesh(NavMesh::build(scene)), renderer(scene) {}
  EpisodeSceneContext context() const {
    SceneRef ref;
    ref.kind = SceneRef::Kind::kMesh;
    ref.mesh_path = "three_rooms";
    return {scene, navmesh, renderer, ref, "test"};
  }
  Scene scene;
  NavMesh navmesh;
  Renderer renderer;
};

const World& world() {
  static const World w(test::threeRoomHouse());
  return w;
}

const std::vector<Episode>& episodes() {
  static const std::vector<Episode> e = generateEpisodes(world().context(), 2, 11, EpisodeConfig{});
  return e;
}

TEST(DeriveSeed, DependsOnBothInputs) {
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(1, 1));
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(2, 0));
  EXPECT_EQ(deriveSeed(5, 9), deriveSeed(5, 9));
}

TEST(GenerateEpisodes, MeetsTheTeachRunConstraints) {
  const EpisodeConfig c;
  const World& w = world();
  ASSERT_EQ(episodes().size(), 2u);
  std::set<std::uint32_t> goals;
  for (const Episode& e : episodes()) {
    SCOPED_TRACE(e.id);
    EXPECT_NO_THROW(e.validate());
    goals.insert(e.goal_instance_id);
    const int n = static_cast<int>(e.teach_poses.size());
    EXPECT_GE(n, c.min_poses);
    EXPECT_LE(n, c.max_poses);
    EXPECT_GE(e.teach_geodesic_m.front(), c.min_start_distance_m);
    EXPECT_LE(e.teach_geodesic_m.front(), c.max_start_distance_m);
    EXPECT_NEAR(w.navmesh.geodesicDistance(e.startPose(Difficulty::kEasy).position, e.goal_position), 3.0, 0.3);
    EXPECT_NEAR(e.start_hard.geodesic_m, 5.0, 0.3);
    EXPECT_EQ(e.start_full.index, 0);
    // Every transition is a forward move of at most 0.3 m along the heading or an in-place turn of at most 25°.
    int band = 0, moves = 0;
    for (int i = 1; i < n; ++i) {
      const Vec3d d = e.teach_poses[i].position - e.teach_poses[i - 1].position;
      const double step = std::hypot(d.x(), d.z());
      const double turn = std::abs(wrapAngle(e.teach_poses[i].yaw_rad - e.teach_poses[i - 1].yaw_rad));
      if (step > 1e-9) {
        EXPECT_LT(turn, 1e-9);
        EXPECT_LE(step, 0.3 + 1e-9);
        ++moves;
        band += step >= c.step_min_m - 1e-9 && step <= c.step_max_m + 1e-9;
      } else {
        EXPECT_LE(turn, c.turn_max_deg * std::numbers::pi / 180 + 1e-9);
      }
      EXPECT_TRUE(w.navmesh.isNavigable(e.teach_poses[i].position)) << i;
    }
    EXPECT_GE(band, moves * 3 / 4);  // most moves in [0.2, 0.25]; short segments at corners excepted
    // The goal is visible in the last teach image and is a goal category.
    const Observation last = w.renderer.render(e.teach_poses.back(), e.teach_camera);
    EXPECT_GE(cv::countNonZero(last.instances == static_cast<int>(e.goal_instance_id)), 0.01 * last.instances.total());
    const auto& cats = goalCategories();
    EXPECT_NE(std::find(cats.begin(), cats.end(), e.goal_category), cats.end());
    EXPECT_TRUE(reachedGoal(w.navmesh, e.goal_position, e));
    EXPECT_FALSE(reachedGoal(w.navmesh, e.teach_poses.front().position, e));
    EXPECT_DOUBLE_EQ(e.teach_camera.height_m, 1.31);
  }
  EXPECT_EQ(goals.size(), 2u);  // distinct goals per scene
}

TEST(GenerateEpisodes, IsDeterministic) {
  const auto again = generateEpisodes(world().context(), 2, 11, EpisodeConfig{});
  ASSERT_EQ(again.size(), episodes().size());
  for (std::size_t i = 0; i < again.size(); ++i)
    EXPECT_EQ(episodeToJson(again[i]).dump(), episodeToJson(episodes()[i]).dump());
}

TEST(GenerateEpisodes, FailsClearlyOnUnusableScenes) {
  const World no_goals(test::threeRoomHouse(false));  // a single goal instance (the table)
  EpisodeConfig c;
  c.min_start_distance_m = 30.0;  // farther than any path in the scene
  c.max_start_distance_m = 40.0;
  c.max_start_tries = 20;
  try {
    generateEpisodes(world().context(), 1, 1, c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("made 0 of 1 episodes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(generateEpisodes(world().context(), 0, 1, EpisodeConfig{}), Error);
  EXPECT_THROW(generateEpisodes(no_goals.context(), 2, 1, EpisodeConfig{}), Error);  // one goal instance, two episodes
}

TEST(CheckEpisodeInScene, NamesAPoseOffTheNavmesh) {
  Episode e = episodes().front();
  EXPECT_NO_THROW(checkEpisodeInScene(e, world().navmesh));
  e.teach_poses[5].position = Vec3d(40.0, 0.0, 40.0);  // outside the house
  try {
    checkEpisodeInScene(e, world().navmesh);
    FAIL();
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("teach pose 5 at (40.000"), std::string::npos) << err.what();
  }
}

TEST(RenderTeachRun, StoresQuantisedDepthAndSelectsAltGoal) {
  const Episode& e = episodes().front();
  const auto frames = renderTeachRun(world().renderer, e);
  ASSERT_EQ(frames.size(), e.teach_poses.size());
  cv::Mat q = quantizeDepth(frames.back().depth);
  EXPECT_EQ(cv::norm(q, frames.back().depth, cv::NORM_INF), 0.0);
  const EpisodeConfig c;
  const auto alt = selectAltGoal(world().scene, world().navmesh, e, frames, c);
  ASSERT_TRUE(alt.has_value());
  EXPECT_NE(alt->instance_id, e.goal_instance_id);
  EXPECT_GE(alt->image_index, static_cast<int>(std::floor(0.7 * frames.size())));
  EXPECT_NE(alt->category, "wall");
  EXPECT_NE(alt->category, "floor");
  EXPECT_TRUE(std::isfinite(world().navmesh.geodesicDistance(alt->position, e.goal_position)));
  EXPECT_GT(cv::countNonZero(frames[alt->image_index].instances == static_cast<int>(alt->instance_id)), 0);
  EXPECT_THROW(selectAltGoal(world().scene, world().navmesh, e, {}, c), Error);
}

}  // namespace
}  // namespace tango::sim
