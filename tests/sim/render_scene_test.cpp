#include "sim/render_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "sim/house_generator.hpp"
#include "sim/scene_subdivide.hpp"

namespace tango::sim::raster {
namespace {

std::vector<Vec3f> randomPoints(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  std::vector<Vec3f> points(static_cast<std::size_t>(n));
  for (auto& p : points) p = Vec3f(u(rng), u(rng), u(rng));
  return points;
}

TEST(SplitSpatially, MakesSmallRunsOfNearbyItemsDeterministically) {
  const std::vector<Vec3f> points = randomPoints(1000, 3);
  std::vector<std::uint32_t> items(points.size());
  std::iota(items.begin(), items.end(), 0u);
  std::vector<std::uint32_t> again = items;
  const auto bounds = splitSpatially(items, points, 64);
  EXPECT_EQ(bounds, splitSpatially(again, points, 64));
  EXPECT_EQ(items, again);
  std::vector<std::uint32_t> sorted = items;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);  // a permutation
  ASSERT_EQ(bounds.front(), 0u);
  ASSERT_EQ(bounds.back(), items.size());
  // 1000 items halved until <= 64: 16 runs of 62 or 63.
  EXPECT_EQ(bounds.size(), 17u);
  for (std::size_t r = 0; r + 1 < bounds.size(); ++r) {
    EXPECT_LE(bounds[r + 1] - bounds[r], 64u);
    Eigen::AlignedBox3f box;
    for (auto k = bounds[r]; k < bounds[r + 1]; ++k) box.extend(points[items[k]]);
    // A run of a 16th of uniform points in a 20 m cube spans about half of it per axis.
    EXPECT_LT(box.volume(), 20.0f * 20.0f * 20.0f / 4.0f);
  }
  std::vector<std::uint32_t> none;
  EXPECT_EQ(splitSpatially(none, points, 64), std::vector<std::uint32_t>{0});
}

TEST(BuildBvh, EveryNodeBoundsItsChildrenAndEachBoxIsOneLeaf) {
  std::vector<Eigen::AlignedBox3f> boxes;
  for (const Vec3f& p : randomPoints(37, 5)) boxes.emplace_back(p, p + Vec3f::Constant(0.5f));
  const std::vector<BvhNode> nodes = buildBvh(boxes);
  ASSERT_EQ(nodes.size(), 2 * boxes.size() - 1);  // a full binary tree
  std::vector<int> leaf_count(boxes.size(), 0);
  for (const BvhNode& n : nodes) {
    if (n.cluster >= 0) {
      ++leaf_count[static_cast<std::size_t>(n.cluster)];
      EXPECT_TRUE(n.box.isApprox(boxes[static_cast<std::size_t>(n.cluster)]));
    } else {
      EXPECT_TRUE(n.box.contains(nodes[n.left].box) && n.box.contains(nodes[n.right].box));
    }
  }
  for (int c : leaf_count) EXPECT_EQ(c, 1);
  EXPECT_TRUE(buildBvh({}).empty());
}

TEST(RenderScene, ClustersPartitionEachInstanceAndRanksFollowTheSceneOrder) {
  const Scene scene = subdivideScene(generateHouse(3), 0.5);
  const RenderScene rs(scene, 0.35f, 0.65f);
  ASSERT_EQ(rs.insts.size(), scene.instances.size());
  std::vector<int> seen(rs.tris.size(), 0);
  for (std::size_t c = 0; c < rs.clusters.size(); ++c) {
    const Cluster& cl = rs.clusters[c];
    EXPECT_LE(cl.tri_end - cl.tri_begin, kClusterTriangles);
    const Inst& inst = rs.insts[cl.inst];
    EXPECT_GE(cl.tri_begin, inst.tri_begin);
    EXPECT_LE(cl.tri_end, inst.tri_end);
    for (auto t = cl.tri_begin; t < cl.tri_end; ++t) {
      ++seen[t];
      for (auto v : rs.tris[t].v) {
        EXPECT_GE(v, cl.vert_begin);
        EXPECT_LT(v, cl.vert_end);
        EXPECT_TRUE(cl.box.contains(rs.verts[v]));
      }
      // Ranks of an instance's triangles are its own consecutive range.
      EXPECT_GE(rs.tris[t].rank, inst.rank_begin);
      EXPECT_LT(rs.tris[t].rank, inst.rank_begin + (inst.tri_end - inst.tri_begin));
    }
  }
  for (int s : seen) ASSERT_EQ(s, 1);
  // Normal cones: a cluster reported back-facing from an eye has only back faces there.
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<float> u(-8.0f, 8.0f);
  int culled = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3f eye(u(rng), 0.5f * u(rng), u(rng));
    for (const Cluster& cl : rs.clusters) {
      if (!cl.backFacing(eye)) continue;
      ++culled;
      for (auto t = cl.tri_begin; t < cl.tri_end; ++t) ASSERT_LT(rs.tris[t].n.dot(eye) - rs.tris[t].d, 0.0f);
    }
  }
  EXPECT_GT(culled, 200 * static_cast<int>(rs.clusters.size()) / 4);  // about half face away from any eye
  for (std::uint32_t r = 0; r < rs.tris.size(); ++r) ASSERT_EQ(rs.byRank(r).rank, r);
  EXPECT_EQ(rs.bvh.size(), 2 * rs.clusters.size() - 1);
}

TEST(RenderScene, ShadeClassesGroupByInstanceAndAxisInRanges) {
  // Dense: subdivided walls' normals differ in the last bits, so one (instance, axis) has
  // several shades: groups of more than one class.
  const Scene scene = subdivideScene(generateHouse(2), 0.3);
  const RenderScene rs(scene, 0.35f, 0.65f);
  ASSERT_FALSE(rs.shade_classes.empty());
  bool multi_class_group = false;
  for (std::size_t c = 0; c < rs.shade_classes.size(); ++c) {
    const ShadeClass& sc = rs.shade_classes[c];
    ASSERT_TRUE(sc.sameGroup(static_cast<std::int32_t>(c)));
    EXPECT_FALSE(sc.sameGroup(-1));  // pixels of no class (nothing, attribute textures) never join
    multi_class_group = multi_class_group || sc.group_end - sc.group_begin > 1;
    for (std::int32_t o = 0; o < static_cast<std::int32_t>(rs.shade_classes.size()); ++o) {
      const ShadeClass& other = rs.shade_classes[static_cast<std::size_t>(o)];
      EXPECT_EQ(sc.sameGroup(o), other.inst == sc.inst && other.axis == sc.axis) << c << " vs " << o;
    }
  }
  EXPECT_TRUE(multi_class_group);
  for (const Tri& t : rs.tris) {
    ASSERT_GE(t.shade_class, 0);  // all procedural
    const ShadeClass& sc = rs.shade_classes[static_cast<std::size_t>(t.shade_class)];
    EXPECT_EQ(sc.inst, t.inst);
    EXPECT_EQ(sc.axis, t.axis);
    EXPECT_EQ(sc.shade, t.shade_front);
  }
}

}  // namespace
}  // namespace tango::sim::raster
