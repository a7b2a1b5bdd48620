#include "perception/classical/graph_segmenter.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "perception/classical_fixtures.hpp"

namespace tango::perception {
namespace {

// Best IoU of the ground-truth mask against any segment.
double bestIoU(const Segments& segs, const cv::Mat& truth) {
  double best = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) best = std::max(best, test::iou(segs.fullMask(i), truth));
  return best;
}

Segments segmentScene(const test::SyntheticScene& s, const GraphSegmenterConfig& config = {}) {
  return makeGraphSegmenter(config)->segment(Observation{s.rgb, {}, {}});
}

TEST(GraphSegmenter, FindsTexturedRectangles) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto scene = test::rectangleScene(seed);
    const Segments segs = segmentScene(scene);
    segs.validate();
    ASSERT_FALSE(segs.empty());
    for (std::size_t i = 0; i < scene.rects.size(); ++i)
      EXPECT_GT(bestIoU(segs, scene.labels == static_cast<int>(i + 1)), 0.8) << "seed " << seed << " rect " << i;
  }
}

TEST(GraphSegmenter, FindsRectanglesInTheSecondView) {
  const auto scene = test::warpScene(test::rectangleScene(4), test::nearbyView());
  const Segments segs = segmentScene(scene);
  for (int i = 1; i <= 4; ++i) EXPECT_GT(bestIoU(segs, scene.labels == i), 0.8) << "rect " << i;
}

TEST(GraphSegmenter, AreaDescendingDisjointAndAboveMinimumArea) {
  GraphSegmenterConfig config;
  config.min_area_fraction = 0.01;
  const auto scene = test::rectangleScene(5);
  const Segments segs = segmentScene(scene, config);
  segs.validate();
  const int min_area = static_cast<int>(std::ceil(0.01 * 320 * 240));
  cv::Mat cover(240, 320, CV_32SC1, cv::Scalar(0));
  for (std::size_t i = 0; i < segs.size(); ++i) {
    EXPECT_GE(segs.items[i].area, min_area);
    if (i > 0) {
      EXPECT_LE(segs.items[i].area, segs.items[i - 1].area);
    }
    cv::Mat m;
    segs.fullMask(i).convertTo(m, CV_32SC1, 1.0 / 255.0);
    cover += m;
  }
  double hi = 0;
  cv::minMaxLoc(cover, nullptr, &hi);
  EXPECT_EQ(hi, 1.0);  // no pixel in two segments
}

TEST(GraphSegmenter, CapsCountKeepingTheLargest) {
  GraphSegmenterConfig fine;
  fine.k = 50;  // many small regions
  fine.min_area_fraction = 0.0005;
  fine.merge_lab_distance = 0;
  fine.max_segments = 10000;
  const auto scene = test::rectangleScene(6);
  const Segments all = segmentScene(scene, fine);
  ASSERT_GT(all.size(), 5u);
  GraphSegmenterConfig capped = fine;
  capped.max_segments = 5;
  const Segments top = segmentScene(scene, capped);
  ASSERT_EQ(top.size(), 5u);
  for (std::size_t i = 0; i < top.size(); ++i) EXPECT_EQ(top.items[i].area, all.items[i].area);
}

TEST(GraphSegmenter, UniformImageIsOneSegment) {
  const cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
  const Segments segs = makeGraphSegmenter({})->segment(Observation{rgb, {}, {}});
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_EQ(segs.items[0].area, 320 * 240);
}

TEST(GraphSegmenter, Deterministic) {
  const auto scene = test::rectangleScene(7);
  const Segments a = segmentScene(scene), b = segmentScene(scene);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.items[i].bbox, b.items[i].bbox);
    EXPECT_EQ(cv::countNonZero(a.items[i].mask != b.items[i].mask), 0);
  }
}

TEST(GraphSegmenter, MergeRegionsJoinsSmallIntoMostSimilarNeighbour) {
  // Three columns: dark (0), a 1-px stripe of mid-dark (1) and bright (2). The stripe is
  // below the minimum area and closer in colour to the dark column, so it joins it.
  cv::Mat labels(4, 9, CV_32SC1, cv::Scalar(0)), lab(4, 9, CV_32FC3, cv::Scalar(10, 0, 0));
  labels.colRange(4, 5).setTo(1);
  lab.colRange(4, 5).setTo(cv::Scalar(20, 0, 0));
  labels.colRange(5, 9).setTo(2);
  lab.colRange(5, 9).setTo(cv::Scalar(90, 0, 0));
  const cv::Mat merged = mergeRegions(labels, lab, 0.0, 8);
  EXPECT_EQ(merged.at<int>(0, 4), merged.at<int>(0, 0));
  EXPECT_NE(merged.at<int>(0, 4), merged.at<int>(0, 8));
  EXPECT_EQ(merged.at<int>(0, 0), 0);  // relabelled by area: 5 columns before 4
}

TEST(GraphSegmenter, MergeRegionsJoinsThinStrips) {
  // A 2-px strip (mean width 2·area/perimeter ≈ 1.9 px) between two 20-px columns is large
  // enough by area but thinner than 4 px: the blurred edge between two regions, not an object.
  cv::Mat labels(40, 42, CV_32SC1, cv::Scalar(0)), lab(40, 42, CV_32FC3, cv::Scalar(10, 0, 0));
  labels.colRange(20, 22).setTo(1);
  lab.colRange(20, 22).setTo(cv::Scalar(50, 0, 0));
  labels.colRange(22, 42).setTo(2);
  lab.colRange(22, 42).setTo(cv::Scalar(80, 0, 0));
  double hi = 0;
  cv::minMaxLoc(mergeRegions(labels, lab, 0.0, 1, 0.0), nullptr, &hi);
  EXPECT_EQ(hi, 2.0);  // kept without a thickness limit
  const cv::Mat merged = mergeRegions(labels, lab, 0.0, 1, 4.0);
  cv::minMaxLoc(merged, nullptr, &hi);
  EXPECT_EQ(hi, 1.0);
  EXPECT_EQ(merged.at<int>(0, 20), merged.at<int>(0, 41));  // closer in colour to the bright side
}

TEST(GraphSegmenter, RejectsBadInput) {
  auto seg = makeGraphSegmenter({});
  EXPECT_THROW(seg->segment(Observation{}), Error);
  EXPECT_THROW(seg->segment(Observation{cv::Mat(24, 32, CV_8UC1, cv::Scalar(0)), {}, {}}), Error);
  EXPECT_THROW(seg->segment(Observation{cv::Mat(24, 32, CV_8UC3), cv::Mat(10, 10, CV_32FC1), {}}), Error);
  EXPECT_THROW(graphSegment(cv::Mat(24, 32, CV_32FC3), {}), Error);
  GraphSegmenterConfig bad;
  bad.max_segments = 0;
  EXPECT_THROW(makeGraphSegmenter(bad), Error);
  bad = {};
  bad.k = -1;
  EXPECT_THROW(makeGraphSegmenter(bad), Error);
  EXPECT_THROW(mergeRegions(cv::Mat(4, 4, CV_32SC1, cv::Scalar(-1)), cv::Mat(4, 4, CV_32FC3), 0, 1), Error);
  EXPECT_THROW(mergeRegions(cv::Mat(4, 4, CV_32SC1, cv::Scalar(16)), cv::Mat(4, 4, CV_32FC3), 0, 1), Error);
  EXPECT_THROW(mergeRegions(cv::Mat(4, 4, CV_32SC1, cv::Scalar(0)), cv::Mat(4, 5, CV_32FC3), 0, 1), Error);
}

}  // namespace
}  // namespace tango::perception
