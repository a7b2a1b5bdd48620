#include "topomap/object_graph.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <random>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

// n nodes over `images` images, node i in image i * images / n, segments numbered.
std::vector<MapNode> makeNodes(int n, int images) {
  std::vector<MapNode> nodes;
  std::vector<int> seg(images, 0);
  for (int i = 0; i < n; ++i) {
    const int im = i * images / n;
    nodes.push_back({im, seg[im]++, 10, Vec2f(0, 0), cv::Rect(0, 0, 1, 1), 0});
  }
  return nodes;
}

TEST(GraphDistances, ExactOnHandBuiltGraph) {
  // Images {0,1,2} {3,4} {5}: 0-1-2 intra chain, 2=3 inter, 3-4 intra, 4=5 inter, 0=5 absent.
  const ObjectGraph g(3, makeNodes(6, 3),
                      {{0, 1, EdgeKind::kIntra}, {1, 2, EdgeKind::kIntra}, {2, 3, EdgeKind::kInter},
                       {3, 4, EdgeKind::kIntra}, {4, 5, EdgeKind::kInter}});
  const int target = 5;
  const auto d = graphDistances(g, std::span<const int>(&target, 1));
  // 5←4 free, 4←3 one hop, 3←2 free, then one hop per intra edge back to 0.
  EXPECT_EQ(d, (std::vector<int>{3, 2, 1, 1, 0, 0}));
}

TEST(GraphDistances, MultiSourceAndUnreachable) {
  const ObjectGraph g(2, makeNodes(5, 2), {{0, 1, EdgeKind::kIntra}, {3, 4, EdgeKind::kIntra}});
  const std::vector<int> targets{0, 4};
  const auto d = graphDistances(g, targets);
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[1], 1);
  EXPECT_EQ(d[2], kUnreachable);  // isolated
  EXPECT_EQ(d[3], 1);
  EXPECT_EQ(d[4], 0);
  const std::vector<int> bad{7};
  EXPECT_THROW(graphDistances(g, bad), Error);
}

TEST(GraphDistances, MatchesFloydWarshallOnRandomGraphs) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 30;
    std::vector<MapEdge> edges;
    for (int k = 0; k < 60; ++k) {
      const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
      if (a != b) edges.push_back({a, b, (rng() % 2) ? EdgeKind::kIntra : EdgeKind::kInter});
    }
    const ObjectGraph g(5, makeNodes(n, 5), edges);
    std::vector<std::vector<int>> fw(n, std::vector<int>(n, kUnreachable));
    for (int i = 0; i < n; ++i) fw[i][i] = 0;
    for (const auto& e : g.edges()) {
      const int w = edgeWeight(e.kind);
      fw[e.a][e.b] = std::min(fw[e.a][e.b], w);
      fw[e.b][e.a] = std::min(fw[e.b][e.a], w);
    }
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) fw[i][j] = std::min(fw[i][j], fw[i][k] + fw[k][j]);
    const int target = trial % n;
    const auto d = graphDistances(g, std::span<const int>(&target, 1));
    for (int i = 0; i < n; ++i) EXPECT_EQ(d[i], std::min(fw[i][target], kUnreachable)) << trial << " " << i;
  }
}

TEST(ObjectGraph, MergesDuplicateEdgesKeepingTheLighterKind) {
  const ObjectGraph g(1, makeNodes(3, 1),
                      {{1, 0, EdgeKind::kIntra}, {0, 1, EdgeKind::kInter}, {0, 1, EdgeKind::kIntra},
                       {2, 1, EdgeKind::kIntra}});
  ASSERT_EQ(g.edges().size(), 2u);
  EXPECT_EQ(g.edges()[0], (MapEdge{0, 1, EdgeKind::kInter}));
  EXPECT_EQ(g.edges()[1], (MapEdge{1, 2, EdgeKind::kIntra}));
  EXPECT_EQ(g.neighbours(1).size(), 2u);
  EXPECT_EQ(g.firstNode(0), 0);
  EXPECT_EQ(g.nodeOf(0, 2), 2);
  EXPECT_EQ(g.nodeOf(0, 3), -1);
}

TEST(ObjectGraph, RejectsInconsistentInput) {
  EXPECT_THROW(ObjectGraph(1, makeNodes(2, 1), {{0, 2, EdgeKind::kIntra}}), Error);  // out of range
  EXPECT_THROW(ObjectGraph(1, makeNodes(2, 1), {{1, 1, EdgeKind::kIntra}}), Error);  // self-loop
  auto nodes = makeNodes(4, 2);
  std::swap(nodes[0], nodes[3]);
  EXPECT_THROW(ObjectGraph(2, nodes, {}), Error);  // not ordered by image
  nodes = makeNodes(4, 2);
  nodes[1].segment = 5;
  EXPECT_THROW(ObjectGraph(2, nodes, {}), Error);  // segment gap
  EXPECT_THROW(ObjectGraph(1, makeNodes(4, 2), {}), Error);  // image index beyond count
  EXPECT_THROW(ObjectGraph(1, makeNodes(2, 1), {{0, 1, static_cast<EdgeKind>(7)}}), Error);
}

}  // namespace
}  // namespace tango::topomap
