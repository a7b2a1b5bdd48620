#include "perception/classical/felzenszwalb.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/error.hpp"
#include "perception/classical_fixtures.hpp"

namespace tango::perception {
namespace {

cv::Mat floatImage(const cv::Mat& rgb) {
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3);
  return f;
}

int labelCount(const cv::Mat& labels) {
  double hi = 0;
  cv::minMaxLoc(labels, nullptr, &hi);
  return static_cast<int>(hi) + 1;
}

TEST(Felzenszwalb, SplitsTwoFlatColoursAlongTheirBorder) {
  cv::Mat rgb(40, 60, CV_8UC3, cv::Scalar(200, 30, 30));
  rgb(cv::Rect(30, 0, 30, 40)).setTo(cv::Scalar(30, 30, 200));
  const cv::Mat labels = felzenszwalbLabels(floatImage(rgb), 100.0, 10);
  ASSERT_EQ(labelCount(labels), 2);
  // Numbered by first pixel in row-major order: the left half is 0.
  EXPECT_EQ(cv::countNonZero(labels(cv::Rect(0, 0, 30, 40)) == 0), 30 * 40);
  EXPECT_EQ(cv::countNonZero(labels(cv::Rect(30, 0, 30, 40)) == 1), 30 * 40);
}

TEST(Felzenszwalb, SmallComponentsJoinANeighbour) {
  cv::Mat rgb(40, 40, CV_8UC3, cv::Scalar(100, 100, 100));
  rgb(cv::Rect(10, 10, 3, 3)).setTo(cv::Scalar(250, 0, 0));  // 9 pixels, very different colour
  EXPECT_EQ(labelCount(felzenszwalbLabels(floatImage(rgb), 1.0, 5)), 2);   // kept: 9 >= 5
  EXPECT_EQ(labelCount(felzenszwalbLabels(floatImage(rgb), 1.0, 20)), 1);  // merged: 9 < 20
}

TEST(Felzenszwalb, LargerKGivesFewerRegionsAndFindsTheRectangles) {
  const auto scene = test::rectangleScene(3);
  cv::Mat f = floatImage(scene.rgb);
  cv::GaussianBlur(f, f, cv::Size(0, 0), 0.8);
  const int fine = labelCount(felzenszwalbLabels(f, 50.0, 20));
  const cv::Mat coarse_labels = felzenszwalbLabels(f, 2000.0, 20);
  EXPECT_LT(labelCount(coarse_labels), fine);
  // Every rectangle is mostly one region (its majority label covers > 80 % of it).
  for (std::size_t i = 0; i < scene.rects.size(); ++i) {
    const cv::Mat in = coarse_labels(scene.rects[i]);
    std::map<int, int> counts;
    for (int r = 0; r < in.rows; ++r)
      for (int c = 0; c < in.cols; ++c) ++counts[in.at<int>(r, c)];
    int best = 0;
    for (const auto& [l, n] : counts) best = std::max(best, n);
    EXPECT_GT(best, 0.8 * scene.rects[i].area()) << "rect " << i;
  }
}

TEST(Felzenszwalb, DeterministicWithEveryLabelUsed) {
  const auto scene = test::rectangleScene(5);
  const cv::Mat f = floatImage(scene.rgb);
  const cv::Mat a = felzenszwalbLabels(f, 300.0, 40);
  const cv::Mat b = felzenszwalbLabels(f, 300.0, 40);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  std::set<int> used(a.begin<int>(), a.end<int>());
  EXPECT_EQ(static_cast<int>(used.size()), labelCount(a));
  EXPECT_EQ(*used.begin(), 0);
}

TEST(Felzenszwalb, RejectsBadInput) {
  EXPECT_THROW(felzenszwalbLabels(cv::Mat(), 100.0, 10), Error);
  EXPECT_THROW(felzenszwalbLabels(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), 100.0, 10), Error);
  const cv::Mat ok(10, 10, CV_32FC3, cv::Scalar::all(1));
  EXPECT_THROW(felzenszwalbLabels(ok, 0.0, 10), Error);
  EXPECT_THROW(felzenszwalbLabels(ok, std::numeric_limits<double>::quiet_NaN(), 10), Error);
  EXPECT_THROW(felzenszwalbLabels(ok, 100.0, 0), Error);
  cv::Mat nan = ok.clone();
  nan.at<cv::Vec3f>(4, 4)[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(felzenszwalbLabels(nan, 100.0, 10), Error);
}

}  // namespace
}  // namespace tango::perception
