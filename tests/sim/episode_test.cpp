#include "sim/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace tango::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double horizontal(const Vec3d& v) { return std::hypot(v.x(), v.z()); }

// Checks the teach-run invariants: each transition is either a forward move along the
// current heading or an in-place turn; returns the moves and turns for further checks.
struct Transitions {
  std::vector<double> moves_m;
  std::vector<double> turns_rad;
};
Transitions checkTransitions(const std::vector<Pose>& poses) {
  Transitions t;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Vec3d d = poses[i].position - poses[i - 1].position;
    const double turn = wrapAngle(poses[i].yaw_rad - poses[i - 1].yaw_rad);
    if (horizontal(d) > 1e-9) {
      EXPECT_NEAR(turn, 0.0, 1e-9) << "pose " << i << " moves and turns at once";
      // Heading equals motion direction: the displacement is along the forward vector.
      const Vec3d f = poses[i - 1].forward();
      EXPECT_NEAR((d.x() * f.x() + d.z() * f.z()) / horizontal(d), 1.0, 1e-9) << "pose " << i;
      t.moves_m.push_back(horizontal(d));
    } else {
      EXPECT_GT(std::abs(turn), 1e-9) << "pose " << i << " repeats pose " << i - 1;
      t.turns_rad.push_back(turn);
    }
  }
  return t;
}

TEST(YawTowards, MatchesForwardConvention) {
  const Vec3d o(1, 0, 2);
  for (double yaw : {0.0, 0.5, -2.0, 3.0}) {
    Pose p{o, yaw};
    EXPECT_NEAR(wrapAngle(yawTowards(o, o + p.forward()) - yaw), 0.0, 1e-12);
  }
  EXPECT_NEAR(yawTowards(o, o + Vec3d(0, 0, -1)), 0.0, 1e-12);                // -z: yaw 0
  EXPECT_NEAR(yawTowards(o, o + Vec3d(-1, 0, 0)), std::numbers::pi / 2, 1e-12);  // left turn faces -x
}

TEST(ForwardStepCount, KeepsStepsInBandWhenPossible) {
  const EpisodeConfig c;
  for (double len = 0.8; len < 12.0; len += 0.013) {
    const int n = forwardStepCount(len, c);
    EXPECT_GE(len / n, c.step_min_m - 1e-12) << len;
    EXPECT_LE(len / n, c.step_max_m + 1e-12) << len;
  }
  EXPECT_EQ(forwardStepCount(0.1, c), 1);   // shorter than a step: one short move
  EXPECT_EQ(forwardStepCount(0.25, c), 1);
  EXPECT_EQ(forwardStepCount(0.3, c), 1);   // 0.3 misses the band by 0.05 either way: fewer moves
  EXPECT_EQ(forwardStepCount(0.35, c), 2);  // 0.175 misses by 0.025, 0.35 by 0.1
  for (double len = 0.2; len < 0.8; len += 0.01) {
    const double s = len / forwardStepCount(len, c);
    EXPECT_GE(s, 0.15 - 1e-12) << len;  // worst case of the gaps (0.25, 0.4), (0.5, 0.6), (0.75, 0.8)
    EXPECT_LE(s, 0.3 + 1e-12) << len;
  }
}

TEST(DiscretiseTeachPath, MovesAndTurnsLikeTheReference) {
  const EpisodeConfig c;
  // An L-shaped path with a 90° corner and a 135° corner, then a goal behind-right.
  const std::vector<Vec3d> corners{{0, 0, 0}, {0, 0, -3.1}, {2.4, 0.05, -3.1}, {1.0, 0.05, -1.7}};
  const Vec3d goal_object(2.5, 0.5, -0.5);
  const auto poses = discretiseTeachPath(corners, goal_object, c);
  const Transitions t = checkTransitions(poses);
  for (double m : t.moves_m) {
    EXPECT_GE(m, c.step_min_m - 1e-9);
    EXPECT_LE(m, c.step_max_m + 1e-9);
  }
  for (double r : t.turns_rad) {
    EXPECT_LE(std::abs(r), c.turn_max_deg * kDeg + 1e-9);
    EXPECT_GE(std::abs(r), c.turn_min_deg * kDeg - 1e-9);
  }
  EXPECT_NEAR(poses.front().yaw_rad, 0.0, 1e-12);  // faces the first segment (-z)
  EXPECT_TRUE(poses.front().position.isApprox(corners.front()));
  EXPECT_NEAR(horizontal(poses.back().position - corners.back()), 0.0, 1e-12);
  // Ends facing the goal object (within the smallest turn).
  EXPECT_LE(std::abs(wrapAngle(yawTowards(poses.back().position, goal_object) - poses.back().yaw_rad)),
            c.turn_min_deg * kDeg);
  // Pinned: 13+10+8 = 31 moves (3.1/0.25→13 of 0.238, 2.4→10 of 0.24, 1.98→8 of 0.247) and
  // 4 + 6 turns at the corners (90°/25°→4, 135°/25°→6) + 4 turns to the goal (96.3°/25°→4).
  EXPECT_EQ(t.moves_m.size(), 31u);
  EXPECT_EQ(t.turns_rad.size(), 14u);
  EXPECT_EQ(poses.size(), 1 + 31 + 14u);
}

TEST(DiscretiseTeachPath, InterpolatesHeightAndSkipsDuplicates) {
  const EpisodeConfig c;
  const std::vector<Vec3d> corners{{0, 0, 0}, {0, 0, 0}, {1, 0.1, 0}};
  const auto poses = discretiseTeachPath(corners, Vec3d(2, 0, 0), c);
  ASSERT_EQ(poses.size(), 5u);  // start + 4 moves of 0.25; already faces the face point
  EXPECT_NEAR(poses[2].position.y(), 0.05, 1e-12);
  EXPECT_NEAR(poses.front().yaw_rad, -std::numbers::pi / 2, 1e-12);  // faces +x
}

TEST(DiscretiseTeachPath, SinglePointOnlyTurnsToFace) {
  const EpisodeConfig c;
  const auto poses = discretiseTeachPath({Vec3d(0, 0, 0)}, Vec3d(0, 0, -1), c);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_NEAR(poses[0].yaw_rad, 0.0, 1e-12);
}

TEST(DiscretiseTeachPath, RejectsBadInput) {
  const EpisodeConfig c;
  EXPECT_THROW(discretiseTeachPath({}, Vec3d::Zero(), c), Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(discretiseTeachPath({Vec3d(0, 0, 0), Vec3d(nan, 0, 0)}, Vec3d::Zero(), c), Error);
  EXPECT_THROW(discretiseTeachPath({Vec3d(0, 0, 0)}, Vec3d(0, nan, 0), c), Error);
}

TEST(SimplifyCorners, CutsSmallTurnsOnlyWhereWalkable) {
  const EpisodeConfig c;
  // A 3° kink at (0, 0, -2) and a ~90° corner at (0.105, 0, -4).
  const std::vector<Vec3d> corners{{0, 0, 0}, {0, 0, -2}, {0.105, 0, -4}, {2, 0, -4}};
  const auto all = [](const Vec3d&, const Vec3d&) { return true; };
  const auto none = [](const Vec3d&, const Vec3d&) { return false; };
  const auto cut = simplifyCorners(corners, c, all);
  ASSERT_EQ(cut.size(), 3u);
  EXPECT_TRUE(cut[1].isApprox(corners[2]));
  EXPECT_EQ(simplifyCorners(corners, c, none).size(), corners.size());
  // Short segment: the 0.1 m hop is removed.
  const std::vector<Vec3d> hop{{0, 0, 0}, {0, 0, -2}, {0.1, 0, -2}, {0.1, 0, -4}};
  EXPECT_EQ(simplifyCorners(hop, c, all).size(), 3u);
  EXPECT_EQ(simplifyCorners({Vec3d::Zero(), Vec3d(1, 0, 0)}, c, none).size(), 2u);
}

TEST(ClosestStartIndex, ArgminOfSquaredDifferenceFirstOnTies) {
  EXPECT_EQ(closestStartIndex({9.0, 7.0, 5.5, 4.5, 3.1, 2.0, 0.0}, 5.0), 2);  // 5.5 and 4.5 tie exactly: first
  EXPECT_EQ(closestStartIndex({9.0, 7.0, 5.5, 4.5, 3.1, 2.0, 0.0}, 3.0), 4);
  EXPECT_EQ(closestStartIndex({1.0, 1.0}, 3.0), 0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(closestStartIndex({inf, 2.9, 3.0}, 3.0), 2);
  EXPECT_THROW(closestStartIndex({}, 3.0), Error);
  EXPECT_THROW(closestStartIndex({inf}, 3.0), Error);
}

TEST(AssignStarts, UsesDifficultyDistances) {
  Episode e;
  e.id = "e";
  e.goal_instance_id = 3;
  for (int i = 0; i <= 40; ++i) {
    e.teach_poses.push_back({Vec3d(0, 0, -0.25 * i), 0.0});
    e.teach_geodesic_m.push_back(10.0 - 0.25 * i);
  }
  e.goal_position = e.teach_poses.back().position;
  assignStarts(e, EpisodeConfig{});
  EXPECT_EQ(e.start(Difficulty::kEasy).index, 28);  // 10 - 0.25*28 = 3
  EXPECT_EQ(e.start(Difficulty::kHard).index, 20);  // 10 - 0.25*20 = 5
  EXPECT_EQ(e.start(Difficulty::kFull).index, 0);
  EXPECT_DOUBLE_EQ(e.start_hard.geodesic_m, 5.0);
  EXPECT_NO_THROW(e.validate());
  e.start_hard.index = 41;
  EXPECT_THROW(e.validate(), Error);
}

TEST(Difficulty, ParsesNamesAndRejectsOthers) {
  for (Difficulty d : {Difficulty::kEasy, Difficulty::kHard, Difficulty::kFull})
    EXPECT_EQ(parseEnum<Difficulty>(enumName(d)), d);
  EXPECT_THROW(parseEnum<Difficulty>("medium"), Error);
}

TEST(EpisodeConfig, ValidatesFieldsByName) {
  EpisodeConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_DOUBLE_EQ(c.teach_camera.height_m, 1.31);
  EXPECT_DOUBLE_EQ(c.robot_camera.height_m, 0.4);
  c.step_max_m = 0.1;  // below step_min_m
  try {
    c.validate(ConfigKey("episode"));  // named as in a dataset config's episode: keys
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("episode.step_max_m"), std::string::npos) << e.what();
  }
  c = EpisodeConfig{};
  c.max_start_distance_m = 5.0;
  EXPECT_THROW(c.validate(), Error);
  c = EpisodeConfig{};
  c.teach_camera.width = 0;
  EXPECT_THROW(c.validate(), Error);
}

}  // namespace
}  // namespace tango::sim
