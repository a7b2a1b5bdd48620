#include "perception/dnn/clip_traversability.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "core/npy.hpp"
#include "perception/dnn/test_models.hpp"
#include "test_util.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;

// tools/make_test_models.py: the fake tower embeds a crop as its mean normalised colour;
// text row 'floor' = pure green, 'rug' = pure blue.
ClipConfig config() {
  ClipConfig c;
  c.model = test::testModel("clip_image.onnx");
  c.text_embeddings = test::testModel("clip_text.npy");
  c.labels = {"floor", "rug"};
  return c;
}

struct Scene {
  Observation obs;
  Segments segments;
};

// Coloured rectangles on gray, one segment per rectangle.
Scene rectangles(const std::vector<std::pair<cv::Rect, cv::Scalar>>& rects) {
  Scene s;
  s.obs.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(128));
  s.segments.width = 320;
  s.segments.height = 240;
  for (const auto& [r, colour] : rects) {
    s.obs.rgb(r).setTo(colour);
    cv::Mat m(240, 320, CV_8UC1, cv::Scalar(0));
    m(r).setTo(255);
    s.segments.items.push_back(segmentFromMask(m));
  }
  sortByAreaDescending(s.segments);
  return s;
}

const cv::Rect kFloor(0, 160, 320, 80), kWall(40, 20, 100, 100), kTiny(250, 20, 9, 9);

TEST(ClipTraversability, MarksSegmentsAboveTheThreshold) {
  const Scene s = rectangles({{kFloor, {0, 255, 0}}, {kWall, {255, 0, 0}}, {kTiny, {0, 255, 0}}});
  const cv::Mat t = makeClipTraversability(config())->traversable(s.obs, s.segments, cv::Mat());
  ASSERT_EQ(t.type(), CV_8UC1);
  cv::Mat expected(240, 320, CV_8UC1, cv::Scalar(0));
  expected(kFloor).setTo(1);  // the green wall-sized 81-px square is below min_area_px
  EXPECT_EQ(cv::countNonZero(t != expected), 0);
}

TEST(ClipTraversability, NothingTraversableInViewMarksNothing) {
  const Scene s = rectangles({{kWall, {255, 0, 0}}, {kFloor, {128, 0, 0}}});
  EXPECT_EQ(cv::countNonZero(makeClipTraversability(config())->traversable(s.obs, s.segments, {})), 0);
}

TEST(ClipTraversability, ReferenceArgmaxAlwaysMarksOneSegmentPerLabel) {
  ClipConfig c = config();
  c.reference_argmax = true;
  // Red is farther from green and from blue than dark red: both labels pick dark red.
  const Scene s = rectangles({{kWall, {255, 0, 0}}, {kFloor, {128, 0, 0}}});
  const cv::Mat t = makeClipTraversability(c)->traversable(s.obs, s.segments, {});
  EXPECT_EQ(cv::countNonZero(t), kFloor.area());
  EXPECT_EQ(t.at<std::uint8_t>(200, 10), 1);
}

TEST(ClipTraversability, BatchedEqualsSingle) {
  const Scene s = rectangles({{kFloor, {0, 255, 0}}, {kWall, {0, 0, 255}}, {{200, 40, 60, 60}, {255, 0, 0}}});
  ClipConfig c = config();
  const cv::Mat one = makeClipTraversability(c)->traversable(s.obs, s.segments, {});
  c.batch_size = 2;
  const cv::Mat two = makeClipTraversability(c)->traversable(s.obs, s.segments, {});
  EXPECT_EQ(cv::countNonZero(one != two), 0);
  EXPECT_EQ(cv::countNonZero(one), kFloor.area() + kWall.area());  // green floor, blue rug
}

TEST(ClipTraversability, SelectAndCropFunctions) {
  cv::Mat sim = (cv::Mat_<float>(2, 3) << 0.1f, 0.3f, 0.2f, 0.05f, 0.1f, 0.24f);
  EXPECT_EQ(selectTraversable(sim, 0.25, false), (std::vector<bool>{false, true, false}));
  EXPECT_EQ(selectTraversable(sim, 0.25, true), (std::vector<bool>{false, true, true}));
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar::all(0));
  rgb(cv::Rect(0, 0, 160, 240)).setTo(cv::Scalar(255, 255, 255));
  // A 100x50 box: short side 50 -> 224, long 448, centre crop keeps the middle half.
  const cv::Mat crop = clipCrop(rgb, {110, 0, 100, 50});
  ASSERT_EQ(crop.size(), cv::Size(224, 224));
  EXPECT_EQ(crop.at<cv::Vec3b>(100, 0)[0], 255);    // box column 25 -> white
  EXPECT_EQ(crop.at<cv::Vec3b>(100, 223)[0], 0);    // box column 75 -> black
  EXPECT_THROW(clipCrop(rgb, {300, 0, 40, 10}), Error);
}

TEST(ClipTraversability, BadFilesAndInputs) {
  ClipConfig c = config();
  c.input = "pixel_values";
  expectErrorContaining([&] { makeClipTraversability(c); }, {"clip_image.onnx", "no input 'pixel_values'"});
  c = config();
  c.text_embeddings = "/nonexistent/text.npy";
  expectErrorContaining([&] { makeClipTraversability(c); }, {"/nonexistent/text.npy"});
  c = config();
  c.labels = {"floor", "rug", "carpet"};
  expectErrorContaining([&] { makeClipTraversability(c); }, {"clip_text.npy", "2 rows", "3 labels"});
  c = config();
  const auto dir = test::tempDir("clip");
  writeNpy(dir / "d5.npy", cv::Mat(2, 5, CV_32F, cv::Scalar(1)));
  c.text_embeddings = (dir / "d5.npy").string();
  expectErrorContaining([&] { makeClipTraversability(c); }, {"8 dims", "d5.npy", "have 5"});
  c = config();
  c.labels.clear();
  EXPECT_THROW(makeClipTraversability(c), Error);
  const auto trav = makeClipTraversability(config());
  Scene s = rectangles({{kFloor, {0, 255, 0}}});
  s.segments.width = 640;
  EXPECT_THROW(trav->traversable(s.obs, s.segments, {}), Error);
  EXPECT_THROW(trav->traversable(Observation{}, Segments{}, {}), Error);
}

}  // namespace
}  // namespace tango::perception
