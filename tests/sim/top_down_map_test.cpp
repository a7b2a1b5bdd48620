#include "sim/top_down_map.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "episode_fixtures.hpp"
#include "sim/episode_generator.hpp"

namespace tango::sim {
namespace {

TEST(TopDownFrame, MapsWorldToPixels) {
  Eigen::AlignedBox3f box(Vec3f(0, 0, 0), Vec3f(2, 1, 1));
  const TopDownFrame f = TopDownFrame::around(box, 0.5, 0.1);
  EXPECT_EQ(f.width, 30);  // (2 + 2·0.5) / 0.1
  EXPECT_EQ(f.height, 20);
  EXPECT_EQ(f.toPixel(Vec3d(-0.5, 0, -0.5)), cv::Point(0, 0));
  EXPECT_EQ(f.toPixel(Vec3d(0.05, 7, 0.26)), cv::Point(5, 7));
  EXPECT_THROW(TopDownFrame::around(Eigen::AlignedBox3f(), 0.5, 0.1), Error);
  EXPECT_THROW(TopDownFrame::around(box, 0.5, 1e-5), Error);  // too many pixels
}

TEST(ComposeTopDown, ShadesNavigableAndTintsInstances) {
  const Scene scene = test::threeRoomHouse();
  cv::Mat rgb(2, 3, CV_8UC3, cv::Scalar(100, 100, 100));
  cv::Mat ids(2, 3, CV_32SC1, cv::Scalar(0));
  cv::Mat nav(2, 3, CV_8UC1, cv::Scalar(0));
  ids.at<int>(0, 1) = 1;  // floor
  ids.at<int>(0, 2) = static_cast<int>(scene.instancesOfCategories({"chair"}).front());
  ids.at<int>(1, 0) = 2;  // wall
  nav.at<std::uint8_t>(0, 1) = 255;
  const cv::Mat out = composeTopDown(scene, rgb, ids, nav);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));  // nothing there
  EXPECT_EQ(out.at<cv::Vec3b>(1, 0), cv::Vec3b(70, 70, 70));     // wall
  const cv::Vec3b floor = out.at<cv::Vec3b>(0, 1);
  EXPECT_GT(floor[1], floor[0]);  // navigable floor is green-tinted
  EXPECT_NE(out.at<cv::Vec3b>(0, 2), cv::Vec3b(100, 100, 100));  // chair tinted by its id
  EXPECT_THROW(composeTopDown(scene, rgb, ids, cv::Mat(3, 3, CV_8UC1)), Error);
  EXPECT_THROW(composeTopDown(scene, rgb, cv::Mat(2, 3, CV_16UC1), nav), Error);
}

TEST(DrawTopDownMap, DrawsTheEpisode) {
  const Scene scene = test::threeRoomHouse();
  const NavMesh navmesh = NavMesh::build(scene);
  const Renderer renderer(scene);
  SceneRef ref;
  ref.kind = SceneRef::Kind::kMesh;
  const auto episodes = generateEpisodes({scene, navmesh, renderer, ref, "t"}, 1, 3, EpisodeConfig{});
  TopDownOptions options;
  options.metres_per_pixel = 0.05;
  const cv::Mat plain = drawTopDownMap(scene, navmesh, renderer, nullptr, options);
  const cv::Mat drawn = drawTopDownMap(scene, navmesh, renderer, &episodes.front(), options);
  ASSERT_EQ(plain.type(), CV_8UC3);
  EXPECT_EQ(plain.cols, 262);  // (12 m + 0.1 m of wall + 2·0.5 m margin) / 0.05
  EXPECT_EQ(plain.rows, 102);  // (4 m + 0.1 m + 2·0.5 m) / 0.05
  const TopDownFrame f = TopDownFrame::around(scene.bounds(), options.margin_m, options.metres_per_pixel);
  // The full start marker is green, the goal marker red.
  const cv::Vec3b start = drawn.at<cv::Vec3b>(f.toPixel(episodes.front().teach_poses.front().position));
  EXPECT_EQ(start, cv::Vec3b(0, 170, 0));
  const cv::Vec3b goal = drawn.at<cv::Vec3b>(f.toPixel(episodes.front().goal_position));
  EXPECT_EQ(goal, cv::Vec3b(220, 0, 0));
  // The legend names those colours: teach path, three starts, goal (+ alt goal).
  const auto legend = episodeOverlayLegend(false);
  ASSERT_EQ(legend.size(), 5u);
  EXPECT_EQ(legend[1].label, "start: full (teach start)");
  EXPECT_EQ(legend[1].rgb, cv::Scalar(start[0], start[1], start[2]));
  EXPECT_EQ(legend[4].rgb, cv::Scalar(goal[0], goal[1], goal[2]));
  EXPECT_EQ(episodeOverlayLegend(true).back().label, "alt goal");
  cv::Mat diff;
  cv::absdiff(plain, drawn, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 100);
  TopDownOptions bad;
  bad.metres_per_pixel = 0;
  EXPECT_THROW(drawTopDownMap(scene, navmesh, renderer, nullptr, bad), Error);
}

}  // namespace
}  // namespace tango::sim
