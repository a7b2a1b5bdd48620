#include "perception/dnn/superpoint_lightglue.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;

// Single white pixels, in row-major order, in cells >= 2 apart with distinct in-cell
// offsets: the fake SuperPoint (tools/make_test_models.py) fires exactly on them and
// gives each offset its own descriptor.
const std::vector<cv::Point> kDots{{21, 13}, {190, 30}, {70, 43}, {133, 90}, {250, 150}, {60, 200}, {290, 220}};
const cv::Point kShift(16, 8);  // whole cells, so every dot keeps its offset

Observation dots(cv::Point shift = {0, 0}) {
  Observation obs;
  obs.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0));
  for (const auto& p : kDots) obs.rgb.at<cv::Vec3b>(p + shift) = {255, 255, 255};
  return obs;
}

// Three boxes around the dots: {1, 2} top left, {0} top right, {3, 4, 5, 6} bottom.
Segments boxes(cv::Point shift = {0, 0}) {
  Segments s;
  s.width = 320;
  s.height = 240;
  for (cv::Rect r : {cv::Rect(0, 0, 110, 60), cv::Rect(170, 10, 60, 40), cv::Rect(40, 80, 260, 150)}) {
    cv::Mat m(240, 320, CV_8UC1, cv::Scalar(0));
    m((r + shift) & cv::Rect(0, 0, 320, 240)).setTo(255);
    s.items.push_back(segmentFromMask(m));
  }
  sortByAreaDescending(s);
  return s;
}

SuperPointConfig superpoint() {
  SuperPointConfig c;
  c.model = test::testModel("superpoint.onnx");
  c.resize_long_side = 0;
  c.detection_threshold = 0.01;  // empty fake cells score 1 / (e^10 + 64) per pixel
  return c;
}

LightGlueConfig lightglue() {
  LightGlueConfig c;
  c.model = test::testModel("lightglue.onnx");
  return c;
}

std::vector<SegmentMatch> matchShifted(const SegmentMatcher& m) {
  const auto a = m.extract(dots(), boxes()), b = m.extract(dots(kShift), boxes(kShift));
  return m.match(*a, boxes(), *b, boxes(kShift), false);
}

TEST(SuperPoint, KeypointsAtTheDots) {
  const auto m = makeSuperPointLightGlue(superpoint(), lightglue(), {320, 240});
  const auto f = m->extract(dots(), boxes());
  const auto& sp = dynamic_cast<const SuperPointFeatures&>(*f);
  ASSERT_EQ(sp.keypoints.size(), kDots.size());
  // Equal scores keep row-major order, which is kDots' order.
  for (std::size_t i = 0; i < kDots.size(); ++i) EXPECT_EQ(sp.keypoints[i], cv::Point2f(kDots[i])) << i;
  EXPECT_EQ(sp.descriptors.rows, 7);
  EXPECT_EQ(sp.descriptors.cols, 256);
  EXPECT_NEAR(cv::norm(sp.descriptors.row(3)), 1.0, 1e-5);
}

TEST(SuperPoint, ResizedInputMapsKeypointsBack) {
  SuperPointConfig c = superpoint();
  c.resize_long_side = 640;  // 2x: each dot becomes a 2x2 plateau, NMS keeps its ties
  const auto f = makeSuperPointLightGlue(c, lightglue(), {320, 240})->extract(dots(), boxes());
  const auto& sp = dynamic_cast<const SuperPointFeatures&>(*f);
  EXPECT_EQ(sp.net_size, cv::Size(640, 480));
  ASSERT_GE(sp.keypoints.size(), kDots.size());
  auto nearest = [](cv::Point2f p, const std::vector<cv::Point2f>& set) {
    double best = 1e9;
    for (const auto& q : set) best = std::min(best, cv::norm(p - q));
    return best;
  };
  std::vector<cv::Point2f> dot_f(kDots.begin(), kDots.end());
  for (const auto& p : sp.keypoints) EXPECT_LE(nearest(p, dot_f), 0.75) << p;
  for (const auto& d : dot_f) EXPECT_LE(nearest(d, sp.keypoints), 0.75) << d;
}

TEST(SuperPointLightGlue, MatchesShiftedSegments) {
  const auto m = makeSuperPointLightGlue(superpoint(), lightglue(), {320, 240});
  const auto matches = matchShifted(*m);
  const Segments s = boxes();
  ASSERT_EQ(matches.size(), 3u);
  for (const auto& mt : matches) {
    EXPECT_EQ(mt.source, mt.target);
    // Votes = dots in the box: the bottom box (largest, index 0) holds 4.
    EXPECT_EQ(mt.votes, mt.source == 0 ? 4 : (s.items[mt.source].bbox.width == 110 ? 2 : 1));
  }
}

TEST(SuperPointLightGlue, FixedSizeExportPadsAndTruncates) {
  LightGlueConfig lg = lightglue();
  lg.num_keypoints = 16;
  const auto padded = matchShifted(*makeSuperPointLightGlue(superpoint(), lg, {320, 240}));
  EXPECT_EQ(padded.size(), 3u);
  lg.num_keypoints = 3;  // the first three dots: (21,13), (190,30), (70,43) -> the two top boxes
  const auto cut = matchShifted(*makeSuperPointLightGlue(superpoint(), lg, {320, 240}));
  ASSERT_EQ(cut.size(), 2u);
  for (const auto& mt : cut) EXPECT_NE(mt.source, 0);
}

TEST(SuperPointLightGlue, MutualNearestNeighbourFallback) {
  LightGlueConfig lg = lightglue();
  lg.model = "";
  const auto matches = matchShifted(*makeSuperPointLightGlue(superpoint(), lg, {320, 240}));
  ASSERT_EQ(matches.size(), 3u);
  for (const auto& mt : matches) EXPECT_EQ(mt.source, mt.target);
  // A blank frame has no keypoints and so no matches.
  const auto m = makeSuperPointLightGlue(superpoint(), lg, {320, 240});
  Observation blank;
  blank.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0));
  EXPECT_TRUE(m->match(*m->extract(blank, boxes()), boxes(), *m->extract(dots(), boxes()), boxes(), true).empty());
}

TEST(SuperPointLightGlue, BadModelsAndInputs) {
  SuperPointConfig sp = superpoint();
  sp.model = "/nonexistent/superpoint.onnx";
  expectErrorContaining([&] { makeSuperPointLightGlue(sp, lightglue(), {320, 240}); },
                        {"SuperPoint", "/nonexistent/superpoint.onnx"});
  LightGlueConfig lg = lightglue();
  lg.model = test::testModel("superpoint.onnx");
  expectErrorContaining([&] { makeSuperPointLightGlue(superpoint(), lg, {320, 240}); },
                        {"LightGlue", "superpoint.onnx", "no input 'kpts0'"});
  sp = superpoint();
  sp.model = test::testModel("depth_anything.onnx");
  expectErrorContaining([&] { makeSuperPointLightGlue(sp, lightglue(), {320, 240}); },
                        {"depth_anything.onnx", "no output 'scores'"});
  sp = superpoint();
  sp.max_keypoints = 0;
  EXPECT_THROW(makeSuperPointLightGlue(sp, lightglue(), {320, 240}), Error);
  const auto m = makeSuperPointLightGlue(superpoint(), lightglue(), {320, 240});
  EXPECT_THROW(m->extract(Observation{}, Segments{}), Error);
  class Other : public FrameFeatures {};
  const auto f = m->extract(dots(), boxes());
  EXPECT_THROW(m->match(Other{}, boxes(), *f, boxes(), false), Error);
}

}  // namespace
}  // namespace tango::perception
