#include "sim/navmesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <thread>

#include "core/error.hpp"
#include "nav_fixtures.hpp"

namespace tango::sim {
namespace {

const NavMesh& wallNavMesh() {
  static const NavMesh nav = NavMesh::build(test::wallScene());
  return nav;
}

// Length of the shortest path from a to b (xz) around the +x end of the wall
// x <= 3, |z| <= 0.1 inflated by radius r: tangent segment, arc around the rounded
// corner, the flat end face, and the mirror image (a and b mirror each other in z = 0).
double analyticAroundWallEnd(const Vec2d& a, double r) {
  const Vec2d corner(3.0, -0.1);
  const Vec2d ca = a - corner;
  const double d = ca.norm();
  const double phi_a = std::atan2(ca.y(), ca.x());
  const double phi_t = phi_a + std::acos(r / d);  // tangent point on the far (-z) side
  const double half = std::sqrt(d * d - r * r) + r * std::abs(phi_t) + 0.1;
  return 2.0 * half;
}

TEST(NavMeshConfig, RejectsBadValues) {
  auto expect_bad = [](auto edit) {
    NavMeshConfig c;
    edit(c);
    EXPECT_THROW(c.validate(), Error);
  };
  expect_bad([](NavMeshConfig& c) { c.agent_radius_m = -0.1; });
  expect_bad([](NavMeshConfig& c) { c.agent_height_m = 0.0; });
  expect_bad([](NavMeshConfig& c) { c.cell_size_m = std::numeric_limits<double>::quiet_NaN(); });
  expect_bad([](NavMeshConfig& c) { c.cell_height_m = -1.0; });
  expect_bad([](NavMeshConfig& c) { c.agent_max_slope_deg = 90.0; });
  expect_bad([](NavMeshConfig& c) { c.verts_per_poly = 7; });
  expect_bad([](NavMeshConfig& c) { c.verts_per_poly = 2; });
  expect_bad([](NavMeshConfig& c) { c.region_min_size = -1.0; });
  NavMeshConfig ok;
  EXPECT_NO_THROW(ok.validate());
}

TEST(NavMesh, BuildRejectsBadConfigAndEmptyScenes) {
  NavMeshConfig bad;
  bad.agent_radius_m = -1.0;
  EXPECT_THROW(NavMesh::build(test::wallScene(), bad), Error);

  Scene no_floor;  // only a box standing in the air whose top is too small to stand on
  test::addBox(no_floor, {0.0f, 1.0f, 0.0f}, {0.1f, 1.1f, 0.1f}, 2);
  test::addInstances(no_floor);
  EXPECT_THROW(NavMesh::build(no_floor), Error);

  Scene ceiling_only;  // a horizontal quad facing down: not walkable
  test::addQuad(ceiling_only, {0, 2, 0}, {0, 2, 5}, {5, 2, 5}, {5, 2, 0}, -Vec3f::UnitY(), 1);
  test::addInstances(ceiling_only);
  EXPECT_THROW(NavMesh::build(ceiling_only), Error);

  EXPECT_THROW(NavMesh::build(Scene{}), Error);  // no triangles

  Scene huge;  // 2 km square at 5 cm cells: 1.6e9 cells, over the 1e8 limit
  test::addFloor(huge, -1000, -1000, 1000, 1000, 0, 1);
  test::addInstances(huge);
  EXPECT_THROW(NavMesh::build(huge), Error);
}

TEST(NavMesh, GeodesicAroundWallMatchesAnalyticLength) {
  const NavMesh& nav = wallNavMesh();
  const Vec3d a(-2.0, 0.0, -2.0), b(-2.0, 0.0, 2.0);
  const double expected = analyticAroundWallEnd({-2.0, -2.0}, 0.1);  // ≈ 11.14 m
  const double d = nav.geodesicDistance(a, b);
  // Measured 11.23 m (+0.8 %): Recast also erodes the boundary cell, so the path keeps
  // 0.15 m rather than 0.1 m from the wall end.
  EXPECT_NEAR(d, expected, 0.02 * expected);
  EXPECT_NEAR(nav.geodesicDistance(b, a), d, 1e-3);
  // The path bends around the wall end: its corners pass x > 3 and it is much longer
  // than the 4 m straight line through the wall.
  const auto path = nav.shortestPath(a, b);
  ASSERT_GE(path.size(), 3u);
  double max_x = -1e9;
  for (const auto& p : path) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 3.0);
  EXPECT_LT(max_x, 3.3);
}

TEST(NavMesh, GeodesicInOpenFloorIsEuclidean) {
  const NavMesh& nav = wallNavMesh();
  const Vec3d a(-3.0, 0.0, -3.0), b(2.0, 0.0, -1.0);
  EXPECT_NEAR(nav.geodesicDistance(a, b), std::hypot(5.0, 2.0), 1e-3);
  EXPECT_EQ(nav.geodesicDistance(a, a), 0.0);
}

TEST(NavMesh, UnreachableIsInfinite) {
  const NavMesh nav = NavMesh::build(test::twoFloorScene());
  const Vec3d a(-3.0, 0.0, 0.0), b(3.0, 0.0, 0.0);
  EXPECT_TRUE(std::isinf(nav.geodesicDistance(a, b)));
  EXPECT_TRUE(nav.shortestPath(a, b).empty());
  EXPECT_NE(nav.island(a), nav.island(b));
  // Far from any polygon: nothing to snap to.
  EXPECT_TRUE(std::isinf(nav.geodesicDistance(a, Vec3d(30.0, 0.0, 0.0))));
}

TEST(NavMesh, IslandCountsAndAreas) {
  const NavMesh nav = NavMesh::build(test::twoFloorScene());
  ASSERT_EQ(nav.islandCount(), 2);
  // Each 4×10 m floor shrinks on every side by the 0.1 m agent radius plus the one
  // 0.05 m cell that touches the edge (Recast erodes from the boundary cell): 3.7 × 9.7 m.
  const double expected = 3.7 * 9.7;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(nav.islandArea(i), expected, 0.01 * expected);
  EXPECT_NEAR(nav.navigableArea(), nav.islandArea(0) + nav.islandArea(1), 1e-9);
  EXPECT_THROW(nav.islandArea(2), Error);
  EXPECT_THROW(nav.islandArea(-1), Error);
  EXPECT_EQ(nav.island(Vec3d(30.0, 0.0, 0.0)), -1);

  const NavMesh& wall = wallNavMesh();
  EXPECT_EQ(wall.islandCount(), 1);  // the wall top (0.2 m wide) erodes away
  EXPECT_EQ(wall.island(Vec3d(-2, 0, -2)), wall.island(Vec3d(-2, 0, 2)));
}

// A 3×3 m platform on the 10×10 m floor: a 0.1 m step is within agent_max_climb_m
// (0.2 m = one cell height) and joins the floor; a 0.5 m one is a separate island.
TEST(NavMesh, ClimbsLowStepsOnly) {
  auto platform_scene = [](float height) {
    Scene scene;
    test::addFloor(scene, -5, -5, 5, 5, 0, 1);
    test::addBox(scene, {-1.5f, 0.0f, -1.5f}, {1.5f, height, 1.5f}, 2);
    test::addInstances(scene);
    return scene;
  };
  const Vec3d outside(-4.0, 0.0, 0.0), on_top(0.0, 0.5, 0.0);
  const NavMesh low = NavMesh::build(platform_scene(0.1f));
  EXPECT_EQ(low.islandCount(), 1);
  EXPECT_TRUE(std::isfinite(low.geodesicDistance(outside, on_top)));
  const NavMesh high = NavMesh::build(platform_scene(0.5f));
  EXPECT_EQ(high.islandCount(), 2);
  EXPECT_TRUE(std::isinf(high.geodesicDistance(outside, on_top)));
  EXPECT_GT(high.snap(on_top)->y(), 0.4);
  // Walking at the platform from the floor stops at its foot.
  const Vec3d foot = *high.snap(Vec3d(-2.5, 0.0, 0.0));
  const StepResult r = high.tryStep(foot, foot + Vec3d(2.0, 0.0, 0.0));
  EXPECT_TRUE(r.collided);
  EXPECT_LT(r.position.x(), -1.5);
}

TEST(NavMesh, SnapAndIsNavigable) {
  const NavMesh& nav = wallNavMesh();
  const auto on_floor = nav.snap(Vec3d(1.0, 0.5, 1.0));
  ASSERT_TRUE(on_floor.has_value());
  EXPECT_NEAR(on_floor->x(), 1.0, 1e-4);
  EXPECT_NEAR(on_floor->z(), 1.0, 1e-4);
  // The grid origin is shifted so the floor's voxel top lies 2 cm above it (navmesh_build.cpp),
  // not a whole cell height (0.2 m) as with Recast's origin at the scene's lowest point.
  EXPECT_GE(on_floor->y(), -1e-4);
  EXPECT_LE(on_floor->y(), 0.02 + 1e-4);
  EXPECT_TRUE(nav.isNavigable(*on_floor));
  // Inside the wall: snaps to the boundary, 0.1 m (agent radius) beyond the wall face.
  const auto off_wall = nav.snap(Vec3d(0.0, 0.0, 0.02));
  ASSERT_TRUE(off_wall.has_value());
  EXPECT_NEAR(std::abs(off_wall->z()), 0.2, 0.06);
  EXPECT_FALSE(nav.isNavigable(Vec3d(0.0, 0.0, 0.0)));   // in the wall
  EXPECT_FALSE(nav.isNavigable(Vec3d(0.0, 0.0, 4.97)));  // within the radius of the floor edge
  EXPECT_FALSE(nav.isNavigable(Vec3d(1.0, 1.5, 1.0)));   // too far above the floor
  EXPECT_FALSE(nav.snap(Vec3d(20.0, 0.0, 20.0)).has_value());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(nav.snap(Vec3d(nan, 0.0, 0.0)), Error);
  EXPECT_THROW(nav.isNavigable(Vec3d(0.0, 0.0, 0.0), -1.0), Error);
  EXPECT_THROW(nav.geodesicDistance(Vec3d(nan, 0, 0), Vec3d::Zero()), Error);
  EXPECT_THROW(nav.tryStep(Vec3d::Zero(), Vec3d(1e300, 0, 0)), Error);
  EXPECT_THROW(nav.island(Vec3d(0, nan, 0)), Error);
  EXPECT_THROW(nav.shortestPath(Vec3d::Zero(), Vec3d(0, 0, nan)), Error);
}

TEST(NavMesh, RandomPointIsDeterministicAndNavigable) {
  const NavMesh nav = NavMesh::build(test::twoFloorScene());
  int on_left = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const Vec3d p = nav.randomPoint(seed);
    EXPECT_EQ(p, nav.randomPoint(seed));
    ASSERT_TRUE(nav.isNavigable(p)) << "seed " << seed << ": " << p.transpose();
    on_left += p.x() < 0.0;
  }
  // Equal island areas: about half the samples on each floor (binomial sd ≈ 22).
  EXPECT_NEAR(on_left, 1000, 120);
  EXPECT_NE(nav.randomPoint(1), nav.randomPoint(2));
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    EXPECT_EQ(nav.island(nav.randomPoint(seed, 1)), 1);
    EXPECT_EQ(nav.island(nav.randomPoint(seed, 0)), 0);
  }
  EXPECT_THROW(nav.randomPoint(0, 2), Error);
  EXPECT_THROW(nav.randomPoint(0, -1), Error);
  // A second build of the same scene samples the same points.
  const NavMesh again = NavMesh::build(test::twoFloorScene());
  for (std::uint64_t seed = 0; seed < 50; ++seed) EXPECT_EQ(again.randomPoint(seed), nav.randomPoint(seed));
}

TEST(NavMesh, TryStepSlidesAlongWallAndFlagsCollision) {
  const NavMesh& nav = wallNavMesh();
  const Vec3d start = *nav.snap(Vec3d(0.0, 0.0, -1.0));
  // Open floor: full move, no collision.
  const StepResult free_step = nav.tryStep(start, start + Vec3d(0.2, 0.0, 0.0));
  EXPECT_FALSE(free_step.collided);
  EXPECT_NEAR((free_step.position - start).norm(), 0.2, 1e-4);
  // Straight into the wall from 0.25 m away: stops at the eroded boundary (z ≈ -0.2).
  const Vec3d near_wall = *nav.snap(Vec3d(0.0, 0.0, -0.45));
  const StepResult blocked = nav.tryStep(near_wall, near_wall + Vec3d(0.0, 0.0, 0.3));
  EXPECT_TRUE(blocked.collided);
  EXPECT_NEAR(blocked.position.z(), -0.2, 0.06);
  EXPECT_TRUE(nav.isNavigable(blocked.position));
  // Diagonally into the wall: slides along it in +x.
  const StepResult slide = nav.tryStep(near_wall, near_wall + Vec3d(0.3, 0.0, 0.3));
  EXPECT_TRUE(slide.collided);
  EXPECT_GT(slide.position.x() - near_wall.x(), 0.25);
  EXPECT_LT(slide.position.z(), -0.1);
  // Zero move: not a collision.
  EXPECT_FALSE(nav.tryStep(start, start).collided);
}

TEST(NavMesh, TopDownGridMatchesIsNavigable) {
  const NavMesh& nav = wallNavMesh();
  const double y = nav.snap(Vec3d(1.0, 0.0, 1.0))->y();
  // 5 cm pixels: no pixel centre falls exactly on the navmesh boundary (multiples of 5 cm).
  const cv::Mat grid = nav.topDownGrid(-5.0, -5.0, 5.0, 5.0, 0.05, y);
  ASSERT_EQ(grid.rows, 200);
  ASSERT_EQ(grid.cols, 200);
  ASSERT_EQ(grid.type(), CV_8UC1);
  // Row 100 covers z in [0, 0.05] (inside the wall) for x < 3, free beyond the gap.
  EXPECT_EQ(grid.at<std::uint8_t>(100, 40), 0);
  EXPECT_EQ(grid.at<std::uint8_t>(100, 180), 255);
  EXPECT_EQ(grid.at<std::uint8_t>(40, 40), 255);
  EXPECT_EQ(grid.at<std::uint8_t>(1, 40), 0);  // within the radius of the floor edge
  // Navigable fraction ≈ navigable area / box area (pixel-centre sampling).
  EXPECT_NEAR(cv::countNonZero(grid) * 0.0025, nav.navigableArea(), 0.02 * nav.navigableArea());
  EXPECT_THROW(nav.topDownGrid(0, 0, -1, 1, 0.1, 0), Error);
  EXPECT_THROW(nav.topDownGrid(0, 0, 1, 1, 0.0, 0), Error);
  EXPECT_THROW(nav.topDownGrid(0, 0, 1e6, 1e6, 1e-3, 0), Error);
}

TEST(NavMesh, ConcurrentQueriesMatchSerial) {
  const NavMesh& nav = wallNavMesh();
  constexpr int kQueries = 400;
  std::vector<double> serial(kQueries);
  for (int i = 0; i < kQueries; ++i)
    serial[i] = nav.geodesicDistance(nav.randomPoint(2 * i), nav.randomPoint(2 * i + 1));
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 3; ++rep)
        for (int i = t; i < kQueries; i += 2) {
          const Vec3d a = nav.randomPoint(2 * i), b = nav.randomPoint(2 * i + 1);
          if (nav.geodesicDistance(a, b) != serial[i]) ++mismatches[t];
          nav.tryStep(a, b);
        }
    });
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST(NavMesh, MoveKeepsTheMesh) {
  NavMesh a = NavMesh::build(test::twoFloorScene());
  const double area = a.navigableArea();
  NavMesh b = std::move(a);
  EXPECT_EQ(b.navigableArea(), area);
  EXPECT_EQ(b.islandCount(), 2);
}

}  // namespace
}  // namespace tango::sim
