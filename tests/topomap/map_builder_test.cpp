#include "topomap/map_builder.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "topomap/delaunay.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

TEST(MapBuilder, NodesMirrorSegmentsAndEdgesFollowTheSpec) {
  const auto f = test::makeGtFixture(30);
  const TopoMap& map = f.map;
  map.validate();
  ASSERT_EQ(map.imageCount(), 30);
  int total = 0;
  for (const auto& s : map.segments) total += static_cast<int>(s.size());
  EXPECT_EQ(map.graph.nodeCount(), total);
  int intra = 0, inter = 0;
  for (const auto& e : map.graph.edges()) {
    const MapNode &a = map.graph.node(e.a), &b = map.graph.node(e.b);
    if (e.kind == EdgeKind::kIntra) {
      ++intra;
      EXPECT_EQ(a.image, b.image);
    } else {
      ++inter;
      EXPECT_GT(b.image, a.image);
      EXPECT_LE(b.image - a.image, 3);                  // window = 3
      EXPECT_EQ(a.instance_id, b.instance_id);          // gt association
      const double ratio = std::min<double>(a.area, b.area) / std::max(a.area, b.area);
      EXPECT_GT(ratio, 0.5);                            // mapping uses the area test
    }
  }
  EXPECT_GT(intra, 0);
  EXPECT_GT(inter, 0);
  // Intra edges of each image are exactly the Delaunay edges of its centroids.
  for (int i = 0; i < map.imageCount(); ++i) {
    std::vector<Vec2f> c;
    for (const auto& s : map.segments[i].items) c.push_back(s.centroid);
    const auto expected = delaunayEdges(c);
    std::vector<std::pair<int, int>> got;
    const int first = map.graph.firstNode(i);
    for (const auto& e : map.graph.edges())
      if (e.kind == EdgeKind::kIntra && map.graph.node(e.a).image == i) got.emplace_back(e.a - first, e.b - first);
    EXPECT_EQ(got, expected) << "image " << i;
  }
}

TEST(MapBuilder, IsDeterministicAndReportsProgress) {
  auto f = test::makeGtFixture(10);
  std::vector<std::size_t> calls;
  MapMetadata meta = f.map.meta;
  const TopoMap again = buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, meta,
                                 [&](std::size_t done, std::size_t total) {
                                   EXPECT_EQ(total, 20u);
                                   calls.push_back(done);
                                 });
  ASSERT_EQ(calls.size(), 20u);
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], i + 1);
  EXPECT_EQ(again.graph.edges(), f.map.graph.edges());
}

TEST(MapBuilder, ImageWithoutSegmentsGetsOneWholeImageSegment) {
  auto f = test::makeGtFixture(5);
  f.run.frames[2].instances.setTo(0);
  const TopoMap map = buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, f.map.meta);
  ASSERT_EQ(map.segments[2].size(), 1u);
  EXPECT_EQ(map.segments[2].items[0].area, 320 * 240);
  map.validate();
}

TEST(MapBuilder, RejectsBadInput) {
  auto f = test::makeGtFixture(4);
  EXPECT_THROW(buildMap({}, *f.segmenter, *f.matcher, {}, f.map.meta), Error);
  MapBuildConfig bad;
  bad.window = 0;
  EXPECT_THROW(buildMap(f.run.frames, *f.segmenter, *f.matcher, bad, f.map.meta), Error);
  MapMetadata wrong_camera = f.map.meta;
  wrong_camera.camera.width = 640;
  EXPECT_THROW(buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, wrong_camera), Error);
  auto frames = f.run.frames;
  frames[1].instances = cv::Mat(10, 10, CV_32SC1, cv::Scalar(0));
  EXPECT_THROW(buildMap(frames, *f.segmenter, *f.matcher, {}, f.map.meta), Error);
}

}  // namespace
}  // namespace tango::topomap
