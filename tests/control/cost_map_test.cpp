#include "control/cost_map.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango::control {
namespace {

TEST(ErodeGrid, TwoByTwoMarginGrowsTowardLowerRowsAndCols) {
  cv::Mat f(6, 6, CV_8UC1, cv::Scalar(1));
  f.at<std::uint8_t>(2, 3) = 0;  // one obstacle cell
  cv::Mat e;
  const int n = erodeGrid(f, 2, e);
  // E[r, c] = min F[r-1..r, c-1..c]: the hole spreads to (2,4), (3,3), (3,4).
  EXPECT_EQ(n, 36 - 4);
  for (auto [r, c] : {std::pair{2, 3}, {2, 4}, {3, 3}, {3, 4}}) EXPECT_EQ(e.at<std::uint8_t>(r, c), 0) << r << "," << c;
  EXPECT_EQ(e.at<std::uint8_t>(1, 3), 1);
  EXPECT_EQ(e.at<std::uint8_t>(2, 2), 1);
}

TEST(ErodeGrid, BordersNeverErode) {
  const cv::Mat f(5, 7, CV_8UC1, cv::Scalar(1));
  cv::Mat e;
  EXPECT_EQ(erodeGrid(f, 2, e), 35);  // kornia's geodesic border
  EXPECT_EQ(erodeGrid(f, 3, e), 35);
}

TEST(ErodeGrid, KernelOneIsIdentity) {
  cv::Mat f(4, 4, CV_8UC1, cv::Scalar(0));
  f.at<std::uint8_t>(1, 2) = 1;
  cv::Mat e;
  EXPECT_EQ(erodeGrid(f, 1, e), 1);
  EXPECT_EQ(cv::countNonZero(e != f), 0);
}

TEST(CostFromEroded, MatchesOpenCvBoxFilterWithReflect101) {
  cv::Mat e(20, 17, CV_8UC1);
  cv::RNG rng(7);
  for (int r = 0; r < e.rows; ++r)
    for (int c = 0; c < e.cols; ++c) e.at<std::uint8_t>(r, c) = rng.uniform(0, 3) != 0;
  cv::Mat cost;
  costFromEroded(e, 5, 1000.0, cost);
  cv::Mat ef, blur;
  e.convertTo(ef, CV_64F);
  cv::blur(ef, blur, cv::Size(5, 5), cv::Point(-1, -1), cv::BORDER_REFLECT_101);
  cv::Mat expected = (1.0 - blur) * 1000.0 + 1.0;
  double lo = 0;
  cv::minMaxLoc(expected, &lo);
  expected -= lo;
  for (int r = 0; r < e.rows; ++r)
    for (int c = 0; c < e.cols; ++c) EXPECT_NEAR(cost.at<float>(r, c), expected.at<double>(r, c), 1e-3) << r << "," << c;
}

TEST(CostFromEroded, FreeNeighbourhoodCostsZeroObstacleCostsTheScale) {
  cv::Mat e(10, 10, CV_8UC1, cv::Scalar(1));
  e(cv::Rect(0, 0, 5, 10)).setTo(0);  // left half blocked
  cv::Mat cost;
  costFromEroded(e, 5, 1000.0, cost);
  EXPECT_EQ(cost.at<float>(5, 9), 0.f);     // 5x5 all free: C = 1 = min
  EXPECT_EQ(cost.at<float>(5, 0), 1000.f);  // all blocked: 1001 - 1
  // Two of five columns blocked: (1 - 15/25) * 1000, up to float32 rounding of 15/25.
  EXPECT_NEAR(cost.at<float>(5, 5), 400.f, 1e-3);
}

TEST(CostFromEroded, RejectsBadInput) {
  cv::Mat cost;
  EXPECT_THROW(costFromEroded(cv::Mat(), 5, 1000, cost), Error);
  EXPECT_THROW(costFromEroded(cv::Mat(10, 10, CV_32FC1), 5, 1000, cost), Error);
  EXPECT_THROW(costFromEroded(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), 4, 1000, cost), Error);
  EXPECT_THROW(costFromEroded(cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)), 5, 1000, cost), Error);
}

}  // namespace
}  // namespace tango::control
