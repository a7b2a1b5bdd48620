#include "topomap/map_drawing.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

TEST(DrawMap, TilesImagesAndDrawsTheGraph) {
  auto f = test::makeGtFixture(10);
  MapDrawConfig config;
  config.columns = 4;
  const cv::Mat out = drawMap(f.map, config);
  ASSERT_EQ(out.type(), CV_8UC3);
  // 10 images in 4 columns → 3 rows of 160×120 tiles with 4 px padding.
  EXPECT_EQ(out.cols, 4 * (160 + 4) + 4);
  EXPECT_EQ(out.rows, 3 * (120 + 4) + 4);
  // Without stored images the tiles show segment outlines instead; still drawn.
  f.map.images.clear();
  const cv::Mat bare = drawMap(f.map, config);
  EXPECT_EQ(bare.size(), out.size());
  EXPECT_GT(cv::norm(bare, cv::NORM_L1), 0.0);
}

TEST(DrawMap, RejectsBadSettings) {
  const auto f = test::makeGtFixture(3);
  MapDrawConfig config;
  config.columns = 0;
  EXPECT_THROW(drawMap(f.map, config), Error);
  config = {};
  config.first_image = 3;
  EXPECT_THROW(drawMap(f.map, config), Error);
  config = {};
  config.scale = 0;
  EXPECT_THROW(drawMap(f.map, config), Error);
}

}  // namespace
}  // namespace tango::topomap
