#include "topomap/sequence_bridges.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "topomap/global_planner.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

// An image of vertical bands: segment k covers columns [cuts[k], cuts[k+1]).
perception::Segments bands(const std::vector<int>& cuts, int width = 40, int height = 10) {
  perception::Segments s;
  s.width = width;
  s.height = height;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    cv::Mat m = cv::Mat::zeros(height, width, CV_8UC1);
    m.colRange(cuts[k], cuts[k + 1]).setTo(255);
    s.items.push_back(perception::segmentFromMask(m));
  }
  return s;
}

TEST(SequenceBridges, JoinOnlyTheGapBySegmentOverlap) {
  // Images 0 and 1 share a correspondence; image 2 has none with either.
  const std::vector<perception::Segments> segments{bands({0, 20, 40}), bands({0, 10, 40}), bands({0, 30, 40})};
  const std::vector<MapEdge> edges{{0, 1, EdgeKind::kIntra}, {2, 3, EdgeKind::kIntra}, {4, 5, EdgeKind::kIntra},
                                   {1, 3, EdgeKind::kInter}};
  std::vector<MapEdge> bridges = sequenceBridges(segments, edges);
  for (MapEdge& e : bridges) {
    EXPECT_EQ(e.kind, EdgeKind::kSequence);
    if (e.a > e.b) std::swap(e.a, e.b);
  }
  std::sort(bridges.begin(), bridges.end(), [](const MapEdge& x, const MapEdge& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  bridges.erase(std::unique(bridges.begin(), bridges.end()), bridges.end());
  // Image 1's bands [0,10) and [10,40) lie most in image 2's [0,30); image 2's [30,40) in
  // image 1's [10,40).
  const std::vector<MapEdge> expected{{2, 4, EdgeKind::kSequence}, {3, 4, EdgeKind::kSequence},
                                      {3, 5, EdgeKind::kSequence}};
  EXPECT_EQ(bridges, expected);
  // Nothing to bridge once the gap is joined.
  std::vector<MapEdge> joined = edges;
  joined.push_back({0, 5, EdgeKind::kInter});
  EXPECT_TRUE(sequenceBridges(segments, joined).empty());
}

TEST(SequenceBridges, ANearestCentroidWhenNoMaskOverlaps) {
  perception::Segments left = bands({0, 10}), right = bands({0, 5, 10, 40});
  right.items.erase(right.items.begin(), right.items.begin() + 2);  // only [10, 40) is left
  const auto bridges = sequenceBridges({left, right}, {});
  ASSERT_EQ(bridges.size(), 2u);
  for (const MapEdge& e : bridges) EXPECT_EQ(std::pair(e.a, e.b), std::pair(0, 1));
}

// A teach run whose second half shares no instance with its first (as if the view in
// between showed nothing the matcher can find): unreachable before the gap without bridges.
TEST(SequenceBridges, MapBuildReachesTheGoalAcrossAGap) {
  auto f = test::makeGtFixture(12);
  for (int i = 6; i < 12; ++i) {
    cv::Mat& inst = f.run.frames[i].instances;
    cv::add(inst, cv::Scalar(5000), inst, inst != 0);
  }
  for (const bool bridge : {false, true}) {
    MapBuildConfig c;
    c.bridge_gaps = bridge;
    const TopoMap map = buildMap(f.run.frames, *f.segmenter, *f.matcher, c, f.map.meta);
    map.validate();
    int sequence = 0;
    for (const MapEdge& e : map.graph.edges()) {
      if (e.kind != EdgeKind::kSequence) continue;
      ++sequence;
      EXPECT_EQ(map.graph.node(e.a).image, 5);
      EXPECT_EQ(map.graph.node(e.b).image, 6);
    }
    const int goal = map.graph.firstNode(11);
    const std::vector<int> d = graphDistances(map.graph, std::vector<int>{goal});
    const int before_gap = map.graph.firstNode(0);
    if (bridge) {
      EXPECT_GE(sequence, map.graph.nodeCountOf(5));
      EXPECT_LT(d[before_gap], kUnreachable);
    } else {
      EXPECT_EQ(sequence, 0);
      EXPECT_EQ(d[before_gap], kUnreachable);
    }
  }
}

}  // namespace
}  // namespace tango::topomap
