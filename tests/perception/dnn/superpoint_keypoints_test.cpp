#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "perception/dnn/superpoint_lightglue.hpp"

// Tests src/perception/dnn/superpoint_keypoints.cpp: the post-processing on plain arrays.
namespace tango::perception {
namespace {

TEST(SuperPoint, HeatmapNmsAndSelection) {
  cv::Mat scores({1, 65, 1, 2}, CV_32F, cv::Scalar(0));
  scores.ptr<float>(0, 9)[0] = 20;   // cell 0, offset (row 1, col 1)
  scores.ptr<float>(0, 64)[1] = 20;  // cell 1: dustbin
  const cv::Mat heat = superPointHeatmap(scores, false);
  ASSERT_EQ(heat.size(), cv::Size(16, 8));
  EXPECT_NEAR(heat.at<float>(1, 1), 1.0, 1e-6);
  EXPECT_LT(heat.at<float>(0, 9), 1e-6);
  cv::Mat h(20, 20, CV_32F, cv::Scalar(0));
  h.at<float>(5, 5) = 0.9f;
  h.at<float>(5, 8) = 0.8f;   // within radius 4 of a stronger peak
  h.at<float>(12, 12) = 0.7f;
  const cv::Mat nms = simpleNms(h, 4);
  EXPECT_EQ(cv::countNonZero(nms), 2);
  EXPECT_EQ(nms.at<float>(5, 8), 0.f);
  const Keypoints k = selectKeypoints(nms, 0.0, 6, 10);  // (5, 5) is inside the border
  ASSERT_EQ(k.points.size(), 1u);
  EXPECT_EQ(k.points[0], cv::Point2f(12, 12));
  EXPECT_EQ(selectKeypoints(nms, 0.0, 0, 1).points[0], cv::Point2f(5, 5));  // best first
}

TEST(SuperPoint, MatchFilters) {
  cv::Mat s = (cv::Mat_<float>(3, 3) << 0, -5, -5, -5, -1, -0.5f, -5, -3, -4);
  // Row 1's best is column 2, column 2's best is row 1; row 2's best (column 1) prefers row 1.
  EXPECT_EQ(filterMatchScores(s, 0.1), (std::vector<IndexMatch>{{0, 0}, {1, 2}}));
  EXPECT_EQ(filterMatchScores(s, 0.7), (std::vector<IndexMatch>{{0, 0}}));  // exp(-0.5) = 0.61
  cv::Mat d0 = (cv::Mat_<float>(2, 2) << 1, 0, 0, 1), d1 = (cv::Mat_<float>(2, 2) << 0.6f, 0.8f, 1, 0);
  EXPECT_EQ(mutualNearestMatches(d0, d1, 0.7), (std::vector<IndexMatch>{{0, 1}, {1, 0}}));
  EXPECT_EQ(mutualNearestMatches(d0, d1, 0.9), (std::vector<IndexMatch>{{0, 1}}));
  EXPECT_TRUE(mutualNearestMatches(d0, cv::Mat(0, 2, CV_32F), 0.7).empty());
}

TEST(SuperPoint, KeypointNormalisationAsLightGlue) {
  const auto n = normalizeKeypoints({{0, 0}, {320, 240}, {160, 120}}, {320, 240});
  EXPECT_EQ(n[0], cv::Point2f(-1.f, -0.75f));  // the long side spans [-1, 1]
  EXPECT_EQ(n[1], cv::Point2f(1.f, 0.75f));
  EXPECT_EQ(n[2], cv::Point2f(0.f, 0.f));
  EXPECT_THROW(normalizeKeypoints({}, {0, 10}), Error);
}

TEST(SuperPoint, DescriptorSamplingIsBilinearAndUnitLength) {
  // 2 channels on a 2x2 coarse grid (16x16 pixels): channel 0 = 1 everywhere, channel 1
  // = coarse column index. superpoint.py maps pixel x to coarse (x - 3.5) / 11.5.
  cv::Mat d({1, 2, 2, 2}, CV_32F);
  for (int i = 0; i < 4; ++i) {
    d.ptr<float>(0, 0)[i] = 1.f;
    d.ptr<float>(0, 1)[i] = static_cast<float>(i % 2);
  }
  const cv::Mat s = sampleDescriptors(d, {{3.5f, 3.5f}, {15.f, 3.5f}, {9.25f, 9.25f}});
  EXPECT_NEAR(s.at<float>(0, 1), 0.f, 1e-6);  // coarse (0, 0)
  EXPECT_NEAR(s.at<float>(0, 0), 1.f, 1e-6);
  EXPECT_NEAR(s.at<float>(1, 0), s.at<float>(1, 1), 1e-6);  // coarse x = 1: (1, 1) / sqrt 2
  EXPECT_NEAR(s.at<float>(2, 1) / s.at<float>(2, 0), 0.5, 1e-5);  // halfway
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(cv::norm(s.row(r)), 1.0, 1e-5);
  EXPECT_THROW(sampleDescriptors(cv::Mat(2, 2, CV_32F), {}), Error);
  EXPECT_THROW(superPointHeatmap(cv::Mat({1, 64, 2, 2}, CV_32F), false), Error);
}

}  // namespace
}  // namespace tango::perception
