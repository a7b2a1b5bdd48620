#include "topomap/delaunay.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <random>
#include <set>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

using Edges = std::vector<std::pair<int, int>>;

// Brute-force Delaunay: triangle ijk is Delaunay iff no other point lies strictly
// inside its circumcircle; edges = union of their sides. Valid for inputs without four
// co-circular points (random reals).
Edges bruteForceDelaunay(const std::vector<Vec2f>& p) {
  std::set<std::pair<int, int>> edges;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const double ax = p[i].x(), ay = p[i].y(), bx = p[j].x(), by = p[j].y(), cx = p[k].x(), cy = p[k].y();
        const double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
        if (std::abs(d) < 1e-9) continue;
        const double ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) + (cx * cx + cy * cy) * (ay - by)) / d;
        const double uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx) + (cx * cx + cy * cy) * (bx - ax)) / d;
        const double r2 = (ax - ux) * (ax - ux) + (ay - uy) * (ay - uy);
        bool empty = true;
        for (int m = 0; m < n && empty; ++m) {
          if (m == i || m == j || m == k) continue;
          const double dx = p[m].x() - ux, dy = p[m].y() - uy;
          if (dx * dx + dy * dy < r2 * (1 - 1e-9)) empty = false;
        }
        if (empty) edges.insert({i, j}), edges.insert({i, k}), edges.insert({j, k});
      }
  return {edges.begin(), edges.end()};
}

TEST(Delaunay, CompleteGraphForThreeOrFewer) {
  EXPECT_TRUE(delaunayEdges({}).empty());
  EXPECT_TRUE(delaunayEdges({Vec2f(1, 1)}).empty());
  EXPECT_EQ(delaunayEdges({Vec2f(0, 0), Vec2f(5, 5), Vec2f(10, 10)}), (Edges{{0, 1}, {0, 2}, {1, 2}}));  // even collinear
}

TEST(Delaunay, TriangleWithInteriorPoint) {
  // The interior point connects to all three corners: 3 hull + 3 spokes.
  const auto e = delaunayEdges({Vec2f(0, 0), Vec2f(100, 0), Vec2f(50, 80), Vec2f(50, 30)});
  EXPECT_EQ(e, (Edges{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(Delaunay, ConvexQuadUsesTheShorterDiagonal) {
  // A kite: the diagonal 1-3 (length 40) is Delaunay, 0-2 (length 200) is not.
  const auto e = delaunayEdges({Vec2f(0, 100), Vec2f(100, 80), Vec2f(200, 100), Vec2f(100, 120)});
  EXPECT_EQ(e, (Edges{{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(Delaunay, MatchesBruteForceOnRandomPoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> ux(0.f, 320.f), uy(0.f, 240.f);
  for (int trial = 0; trial < 40; ++trial) {  // trial 7 misses a hull edge in raw Subdiv2D
    std::vector<Vec2f> p;
    for (int i = 0; i < 25; ++i) p.emplace_back(ux(rng), uy(rng));
    EXPECT_EQ(delaunayEdges(p), bruteForceDelaunay(p)) << "trial " << trial;
  }
}

TEST(Delaunay, CollinearPointsGiveTheChain) {
  const auto e = delaunayEdges({Vec2f(30, 10), Vec2f(10, 10), Vec2f(20, 10), Vec2f(40, 10), Vec2f(0, 10)});
  EXPECT_EQ(e, (Edges{{0, 2}, {0, 3}, {1, 2}, {1, 4}}));  // order along x: 4,1,2,0,3
}

TEST(Delaunay, DuplicatesAndNearDuplicatesStayConnected) {
  std::vector<Vec2f> p{Vec2f(10, 10), Vec2f(10, 10), Vec2f(50, 10), Vec2f(30, 40), Vec2f(30, 40),
                       Vec2f(30.00001f, 40), Vec2f(80, 80)};
  const auto e = delaunayEdges(p);
  std::vector<int> degree(p.size(), 0);
  for (const auto& [a, b] : e) {
    ASSERT_LT(a, b);
    ++degree[a], ++degree[b];
  }
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_GT(degree[i], 0) << "point " << i;
}

TEST(Delaunay, RejectsNonFinitePoints) {
  EXPECT_THROW(delaunayEdges({Vec2f(0, 0), Vec2f(1, 1), Vec2f(2, 0), Vec2f(NAN, 3)}), Error);
}

}  // namespace
}  // namespace tango::topomap
