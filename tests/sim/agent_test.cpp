#include "sim/agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "nav_fixtures.hpp"

namespace tango::sim {
namespace {

const NavMesh& wallNavMesh() {
  static const NavMesh nav = NavMesh::build(test::wallScene());
  return nav;
}

TEST(Agent, StepMovesAlongHeadingThenTurns) {
  const NavMesh& nav = wallNavMesh();
  const Vec3d start = *nav.snap(Vec3d(-2.0, 0.0, -2.0));
  Agent agent(nav, Pose{start, 0.0});
  // Yaw 0 faces -z; the move uses the heading before the turn.
  const StepResult r = agent.step(0.25, 0.3);
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(agent.pose().position.x(), start.x(), 1e-4);
  EXPECT_NEAR(agent.pose().position.z(), start.z() - 0.25, 1e-4);
  EXPECT_DOUBLE_EQ(agent.pose().yaw_rad, 0.3);
  // Positive steer turned left (counter-clockwise from above): the next step heads -z and -x.
  agent.step(0.2, 0.0);
  EXPECT_NEAR(agent.pose().position.x(), start.x() - 0.2 * std::sin(0.3), 1e-4);
  EXPECT_NEAR(agent.pose().position.z(), start.z() - 0.25 - 0.2 * std::cos(0.3), 1e-4);
}

TEST(Agent, ApplyUsesReferenceYawSign) {
  const NavMesh& nav = wallNavMesh();
  Agent agent(nav, Pose{*nav.snap(Vec3d(-2.0, 0.0, -2.0)), 0.0});
  agent.apply(Command{0.0, 0.2});  // controller yaw > 0 turns right = negative world yaw
  EXPECT_DOUBLE_EQ(agent.pose().yaw_rad, -0.2);
}

TEST(Agent, WalkingIntoWallCollides) {
  const NavMesh& nav = wallNavMesh();
  // Facing +z (yaw pi) towards the wall at z = -0.1 from z = -1.
  Agent agent(nav, Pose{*nav.snap(Vec3d(-1.0, 0.0, -1.0)), std::numbers::pi});
  int collisions = 0;
  for (int i = 0; i < 3; ++i) collisions += agent.step(0.25, 0.0).collided;
  EXPECT_EQ(collisions, 0);  // 0.75 m of open floor
  const StepResult hit = agent.step(0.25, 0.0);
  EXPECT_TRUE(hit.collided);
  EXPECT_LT(agent.pose().position.z(), -0.1);
  EXPECT_TRUE(agent.step(0.25, 0.0).collided);  // still pushing into it
}

TEST(Agent, RandomWalkStaysNavigable) {
  const NavMesh& nav = wallNavMesh();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(0.0, 0.3), steer(-0.5, 0.5);
  Agent agent(nav, Pose{nav.randomPoint(3), 0.0});
  // Steps starting farther than the longest step (0.3 m) from every navmesh boundary
  // (floor edge at |x|, |z| = 4.85; wall band |z| <= 0.25 for x <= 3.15) cannot collide.
  auto in_open = [](const Vec3d& p) {
    return std::abs(p.x()) < 4.5 && std::abs(p.z()) < 4.5 && (std::abs(p.z()) > 0.6 || p.x() > 3.5);
  };
  int collided = 0, collided_in_open = 0, steps_in_open = 0;
  for (int i = 0; i < 10000; ++i) {
    const bool open = in_open(agent.pose().position);
    const StepResult r = agent.step(speed(rng), steer(rng));
    collided += r.collided;
    steps_in_open += open;
    collided_in_open += open && r.collided;
    ASSERT_TRUE(nav.isNavigable(agent.pose().position)) << "step " << i << ": " << agent.pose().position.transpose();
    ASSERT_EQ(r.position, agent.pose().position);
  }
  // The walk is confined to a 10×10 m room and turns slowly, so it meets (and keeps
  // pushing into) walls; it never collides in the open.
  EXPECT_GT(collided, 100);
  EXPECT_GT(steps_in_open, 1000);
  EXPECT_EQ(collided_in_open, 0);
}

TEST(Agent, RejectsNonFiniteInput) {
  const NavMesh& nav = wallNavMesh();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Agent(nav, Pose{Vec3d(nan, 0, 0), 0.0}), Error);
  Agent agent(nav, Pose{*nav.snap(Vec3d::Zero()), 0.0});
  EXPECT_THROW(agent.step(nan, 0.0), Error);
  EXPECT_THROW(agent.step(0.1, std::numeric_limits<double>::infinity()), Error);
}

}  // namespace
}  // namespace tango::sim
