#include "sim/surface_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "sim/scene_builder.hpp"
#include "sim/scene_subdivide.hpp"

namespace tango::sim {
namespace {

TEST(PointTriangleDistance, CoversFaceEdgeAndVertexRegions) {
  const Vec3f a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_FLOAT_EQ(pointTriangleDistance2({0.5f, 0.5f, 3}, a, b, c), 9.0f);     // above the face
  EXPECT_FLOAT_EQ(pointTriangleDistance2({1, -1, 0}, a, b, c), 1.0f);          // beside edge ab
  EXPECT_FLOAT_EQ(pointTriangleDistance2({2, 2, 0}, a, b, c), 2.0f);           // beside edge bc
  EXPECT_FLOAT_EQ(pointTriangleDistance2({-1, -1, 0}, a, b, c), 2.0f);         // beyond vertex a
  EXPECT_FLOAT_EQ(pointTriangleDistance2({3, 0, 4}, a, b, c), 17.0f);          // beyond vertex b
  EXPECT_FLOAT_EQ(pointTriangleDistance2({0.25f, 0.25f, 0}, a, b, c), 0.0f);  // inside
  // Degenerate (collinear) triangles measure to their segments.
  EXPECT_FLOAT_EQ(pointTriangleDistance2({1, 1, 0}, a, b, Vec3f(1, 0, 0)), 1.0f);
}

// A floor (id 1) and a box (id 2) on it; the second triangulation is the first subdivided.
Scene floorAndBox() {
  SceneBuilder b;
  const auto floor = b.addInstance("floor", SurfaceTexture{});
  const auto box = b.addInstance("chair", SurfaceTexture{});
  b.addBox(floor, {-3, -0.1f, -3}, {3, 0, 3});
  b.addBox(box, {0, 0, 0}, {0.5f, 0.8f, 0.5f});
  return b.build();
}

TEST(NearestSurfaceInstances, TransfersIdsBetweenTriangulationsOfOneSurface) {
  const Scene coarse = floorAndBox();
  const Scene fine = subdivideScene(coarse, 0.1);
  std::vector<Vec3f> centroids;
  for (const auto& t : fine.triangles)
    centroids.push_back((fine.vertices[t[0]] + fine.vertices[t[1]] + fine.vertices[t[2]]) / 3.0f);
  const std::vector<std::uint32_t> ids = nearestSurfaceInstances(coarse, centroids, 0.05, 99);
  ASSERT_EQ(ids.size(), fine.triangles.size());
  // Every centroid lies on its own coarse triangle; where the box stands on the floor the
  // box's bottom face and the floor's top face coincide, so either id is right there.
  int same = 0;
  for (std::size_t t = 0; t < ids.size(); ++t) same += ids[t] == fine.triangle_instance[t];
  EXPECT_GT(same, static_cast<int>(0.99 * static_cast<double>(ids.size())));
  for (auto id : ids) EXPECT_TRUE(id == 1 || id == 2);
  // Beyond the distance: the 'none' id; on ties the lower triangle index wins.
  EXPECT_EQ(nearestSurfaceInstances(coarse, {Vec3f(0, 5, 0)}, 0.5, 99), std::vector<std::uint32_t>{99});
  EXPECT_EQ(nearestSurfaceInstances(coarse, {Vec3f(0, 0.9f, 0.25f)}, 0.5, 99), std::vector<std::uint32_t>{2});
  EXPECT_EQ(nearestSurfaceInstances(coarse, centroids, 0.05, 99), ids);  // deterministic
}

TEST(NearestSurfaceInstances, RejectsBadInput) {
  const Scene s = floorAndBox();
  EXPECT_THROW(nearestSurfaceInstances(s, {Vec3f(0, 0, 0)}, 0.0, 0), Error);
  EXPECT_THROW(nearestSurfaceInstances(s, {Vec3f(0, 0, 0)}, std::nan(""), 0), Error);
  EXPECT_THROW(nearestSurfaceInstances(s, {Vec3f(0, std::nanf(""), 0)}, 0.1, 0), Error);
  EXPECT_TRUE(nearestSurfaceInstances(s, {}, 0.1, 0).empty());
}

}  // namespace
}  // namespace tango::sim
