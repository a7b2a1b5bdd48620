#include "nav/nav_goal.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "nav_fixtures.hpp"
#include "test_util.hpp"
#include "topomap/global_planner.hpp"

namespace tango::nav {
namespace {

const test::NavFixture& fixture() {
  static const test::NavFixture f = test::makeNavFixture();
  return f;
}

std::string resolveError(const NavGoal& goal, const InstanceCategories* categories = nullptr) {
  try {
    resolveGoal(fixture().map->map(), goal, categories);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(NavGoal, EveryFormResolvesToTheGoalObject) {
  const auto& f = fixture();
  const topomap::TopoMap& map = f.map->map();
  const int last = map.imageCount() - 1;
  const std::uint32_t goal_id = f.run.goal_instance_id;
  const ResolvedGoal by_instance = resolveGoal(map, NavGoal::instance(goal_id), nullptr);
  EXPECT_EQ(by_instance.image, last);  // the goal object is fully visible in the last image
  EXPECT_EQ(by_instance.instance_id, goal_id);
  const cv::Mat mask = f.run.frames.back().instances == static_cast<int>(goal_id);
  EXPECT_EQ(resolveGoal(map, NavGoal::imageMask(last, mask), nullptr).node, by_instance.node);
  const topomap::MapNode& node = map.graph.node(by_instance.node);
  const int row = static_cast<int>(node.centroid.y()), col = static_cast<int>(node.centroid.x());
  EXPECT_EQ(resolveGoal(map, NavGoal::imagePixel(last, row, col), nullptr).node, by_instance.node);
  EXPECT_EQ(resolveGoal(map, NavGoal::mapNode(by_instance.node), nullptr).node, by_instance.node);
}

TEST(NavGoal, CategoryGoalIsTheLastImagesLargestObjectOfIt) {
  const auto& f = fixture();
  const topomap::TopoMap& map = f.map->map();
  const int last = map.imageCount() - 1;
  const ResolvedGoal floor = resolveGoal(map, NavGoal::lastImageCategory("floor"), &f.categories);
  EXPECT_EQ(floor.image, last);
  EXPECT_EQ(floor.instance_id, 1u);  // the floor band
  const ResolvedGoal chair = resolveGoal(map, NavGoal::lastImageCategory("chair"), &f.categories);
  EXPECT_EQ(chair.image, last);
  // Nodes are area-descending within an image: the first chair node is the largest.
  for (int n = map.graph.firstNode(last); n < chair.node; ++n) EXPECT_NE(*f.categories.categoryOf(map.graph.node(n).instance_id), "chair");
  EXPECT_NE(resolveError(NavGoal::lastImageCategory("sofa"), &f.categories).find("no object of category 'sofa'"),
            std::string::npos);
  EXPECT_NE(resolveError(NavGoal::lastImageCategory("chair")).find("instance id -> category table"), std::string::npos);
}

TEST(NavGoal, GoalsOutsideTheMapAreErrorsSayingWhy) {
  const auto& f = fixture();
  const int nodes = f.map->map().graph.nodeCount();
  EXPECT_NE(resolveError(NavGoal::mapNode(nodes)).find("outside the map's"), std::string::npos);
  EXPECT_NE(resolveError(NavGoal::imageMask(99, cv::Mat(240, 320, CV_8UC1, cv::Scalar(255)))).find("teach image 99"),
            std::string::npos);
  EXPECT_NE(resolveError(NavGoal::imageMask(0, cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)))).find("overlaps"),
            std::string::npos);
  EXPECT_NE(resolveError(NavGoal::imagePixel(0, 240, 0)).find("outside the 320x240"), std::string::npos);
  EXPECT_NE(resolveError(NavGoal::instance(123456)).find("no map node shows instance 123456"), std::string::npos);
  EXPECT_NE(resolveError(NavGoal::stored()).find("stores no goal node"), std::string::npos);
}

TEST(ParseNavGoal, ReadsEveryFormAndRefusesTheRest) {
  EXPECT_EQ(parseNavGoal("map").kind, NavGoal::Kind::kStored);
  EXPECT_EQ(parseNavGoal("node:12").node, 12);
  const NavGoal p = parseNavGoal("image:3,pixel:40,50");
  EXPECT_EQ(p.kind, NavGoal::Kind::kImagePixel);
  EXPECT_EQ(p.image, 3);
  EXPECT_EQ(p.row, 40);
  EXPECT_EQ(p.col, 50);
  EXPECT_EQ(parseNavGoal("category:tv_monitor").category, "tv_monitor");
  EXPECT_EQ(parseNavGoal("instance:7").instance_id, 7u);
  const auto dir = tango::test::tempDir("goal");
  cv::Mat mask(10, 12, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(2, 3, 4, 5)).setTo(1);  // any nonzero value marks the goal
  writeImageAtomic(dir / "mask.png", mask);
  const NavGoal m = parseNavGoal("image:4,mask:" + (dir / "mask.png").string());
  EXPECT_EQ(m.kind, NavGoal::Kind::kImageMask);
  EXPECT_EQ(cv::countNonZero(m.mask), 20);
  for (const char* bad : {"", "node:", "node:x", "node:3x", "image:1", "image:1,pixel:3", "instance:0", "category:",
                          "somewhere"})
    EXPECT_THROW(parseNavGoal(bad), Error) << bad;
  writeImageAtomic(dir / "empty.png", cv::Mat(10, 12, CV_8UC1, cv::Scalar(0)));
  EXPECT_THROW(parseNavGoal("image:4,mask:" + (dir / "empty.png").string()), Error);
  EXPECT_THROW(parseNavGoal("image:4,mask:" + (dir / "missing.png").string()), Error);
}

}  // namespace
}  // namespace tango::nav
