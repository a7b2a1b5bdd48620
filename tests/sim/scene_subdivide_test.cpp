#include "sim/scene_subdivide.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/house_generator.hpp"

namespace tango::sim {
namespace {

double area(const Scene& s) {
  double a = 0.0;
  for (const auto& t : s.triangles)
    a += 0.5 * (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).cast<double>().norm();
  return a;
}

TEST(SubdivideScene, SplitsEachTriangleIntoNSquaredKeepingAreaWindingAndInstances) {
  const Scene house = generateHouse(1);
  const Scene dense = subdivideScene(house, 0.5);
  EXPECT_GT(dense.triangles.size(), 5 * house.triangles.size());
  EXPECT_NEAR(area(dense), area(house), 1e-3 * area(house));
  EXPECT_EQ(dense.instances.size(), house.instances.size());
  for (std::size_t i = 0; i < house.instances.size(); ++i) {
    const auto &a = dense.instances[i].bounds, &b = house.instances[i].bounds;
    EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), 1e-5f) << house.instances[i].name;
    EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), 1e-5f) << house.instances[i].name;
  }
  for (const auto& t : dense.triangles)
    for (int k = 0; k < 3; ++k) ASSERT_LE((dense.vertices[t[(k + 1) % 3]] - dense.vertices[t[k]]).norm(), 0.5f + 1e-4f);
  // Same facing: the summed area vector of an instance is unchanged.
  Vec3d before = Vec3d::Zero(), after = Vec3d::Zero();
  for (const auto* s : {&house, &dense}) {
    Vec3d& sum = s == &house ? before : after;
    for (std::size_t t = 0; t < s->triangles.size(); ++t) {
      const auto& tri = s->triangles[t];
      sum += (s->vertices[tri[1]] - s->vertices[tri[0]]).cross(s->vertices[tri[2]] - s->vertices[tri[0]]).cast<double>();
    }
  }
  EXPECT_NEAR((before - after).norm(), 0.0, 1e-2);
}

TEST(SubdivideScene, ReachesATriangleTargetAndRejectsBadEdges) {
  const Scene house = generateHouse(2);
  const Scene dense = subdivideToTriangles(house, 150000);
  EXPECT_GE(dense.triangles.size(), 150000u);
  EXPECT_LT(dense.triangles.size(), 165000u);  // bisection lands within ~10 %
  EXPECT_EQ(subdivideToTriangles(house, 10).triangles.size(), house.triangles.size());
  EXPECT_THROW(subdivideScene(house, 0.0), Error);
  EXPECT_THROW(subdivideScene(house, std::nan("")), Error);
  EXPECT_THROW(subdivideScene(house, 1e-6), Error);  // over 2^31 triangles
}

}  // namespace
}  // namespace tango::sim
