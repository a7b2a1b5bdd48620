#include "perception/classical/descriptor_knn.hpp"

#include <gtest/gtest.h>

#include <limits>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/classical_fixtures.hpp"

namespace tango::perception {
namespace {

// SIFT-like values below 64 (a small range makes near-ties common) or ORB-like bytes.
cv::Mat randomDescriptors(int rows, int cols, int type, std::uint64_t seed) {
  return test::randomDescriptors(rows, cols, type, seed, 64);
}

// The reference: OpenCV's brute-force two nearest neighbours.
void expectLikeBruteForce(const cv::Mat& a, const cv::Mat& b, const std::vector<TwoNearest>& got) {
  const cv::BFMatcher bf(a.type() == CV_32FC1 ? cv::NORM_L2 : cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(a, b, knn, 2);
  ASSERT_EQ(got.size(), knn.size());
  for (std::size_t i = 0; i < knn.size(); ++i) {
    ASSERT_FALSE(knn[i].empty());
    EXPECT_NEAR(got[i].d1, knn[i][0].distance, 1e-3) << "row " << i;
    if (knn[i].size() > 1) {
      EXPECT_NEAR(got[i].d2, knn[i][1].distance, 1e-3) << "row " << i;
    }
    // Where the nearest is unique the index must agree (ties may pick either).
    if (knn[i].size() == 1 || knn[i][1].distance > knn[i][0].distance + 1e-3) {
      EXPECT_EQ(got[i].best, knn[i][0].trainIdx) << "row " << i;
    }
  }
}

class DescriptorKnnTest : public ::testing::TestWithParam<std::tuple<int, int, int, int>> {};

TEST_P(DescriptorKnnTest, BothDirectionsEqualBruteForce) {
  const auto [type, rows_a, rows_b, cols] = GetParam();
  const cv::Mat a = randomDescriptors(rows_a, cols, type, 1);
  const cv::Mat b = randomDescriptors(rows_b, cols, type, 2);
  const TwoNearestBothWays nn = twoNearestBothWays(a, b);
  expectLikeBruteForce(a, b, nn.forward);
  expectLikeBruteForce(b, a, nn.backward);
}

// Sizes that are and are not multiples of the 4×4 tile and of the 8-lane / 8-byte blocks.
INSTANTIATE_TEST_SUITE_P(Shapes, DescriptorKnnTest,
                         ::testing::Values(std::tuple{CV_32FC1, 97, 130, 128}, std::tuple{CV_32FC1, 64, 64, 128},
                                           std::tuple{CV_32FC1, 13, 7, 19}, std::tuple{CV_8UC1, 101, 66, 32},
                                           std::tuple{CV_8UC1, 20, 20, 61}));

// Byte-valued rows (SIFT's) take the int16 scan, other floats the float scan: both must
// give brute force's neighbours. Halves and values above 255 are not byte-valued.
TEST(DescriptorKnn, FloatsThatAreNotBytesEqualBruteForce) {
  for (const double scale : {0.5, 8.0}) {
    const cv::Mat a = randomDescriptors(37, 128, CV_32FC1, 10) * scale;
    const cv::Mat b = randomDescriptors(29, 128, CV_32FC1, 11) * scale;
    const TwoNearestBothWays nn = twoNearestBothWays(a, b);
    expectLikeBruteForce(a, b, nn.forward);
    expectLikeBruteForce(b, a, nn.backward);
  }
}

// SIFT's own descriptors (byte-valued floats) through the int16 scan: exactly brute force's
// squared distances, so the same neighbours and distances to float rounding.
TEST(DescriptorKnn, SiftDescriptorsEqualBruteForce) {
  cv::Mat image(240, 320, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
  const auto sift = cv::SIFT::create(300);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat a, b;
  sift->detectAndCompute(image, cv::noArray(), ka, a);
  sift->detectAndCompute(image(cv::Rect(8, 6, 300, 220)).clone(), cv::noArray(), kb, b);
  ASSERT_GT(a.rows, 50);  // enough rows to cover many tiles
  ASSERT_GT(b.rows, 50);
  const TwoNearestBothWays nn = twoNearestBothWays(a, b);
  expectLikeBruteForce(a, b, nn.forward);
  expectLikeBruteForce(b, a, nn.backward);
}

// Packed once and passed in (the map side of localisation): the same neighbours.
TEST(DescriptorKnn, PackedRowsGiveTheSameNeighbours) {
  const cv::Mat a = randomDescriptors(45, 128, CV_32FC1, 12);
  const cv::Mat b = randomDescriptors(23, 128, CV_32FC1, 13);
  const PackedDescriptors pa = packDescriptors(a), pb = packDescriptors(b);
  const TwoNearestBothWays nn = twoNearestBothWays(a, b, &pa, &pb);
  expectLikeBruteForce(a, b, nn.forward);
  expectLikeBruteForce(b, a, nn.backward);
}

// Every scan this CPU has (the fastest is what kAuto took above) on SIFT-like rows whose
// sizes are and are not whole tiles: brute force's neighbours.
TEST(DescriptorKnn, EachScanEqualsBruteForce) {
  for (const KnnScan scan : {KnnScan::kFloat, KnnScan::kInt16Avx2, KnnScan::kAuto}) {
    const cv::Mat a = randomDescriptors(97, 128, CV_32FC1, 20);
    const cv::Mat b = randomDescriptors(130, 128, CV_32FC1, 21);
    const TwoNearestBothWays nn = twoNearestBothWays(a, b, nullptr, nullptr, scan);
    SCOPED_TRACE(static_cast<int>(scan));
    expectLikeBruteForce(a, b, nn.forward);
    expectLikeBruteForce(b, a, nn.backward);
  }
}

TEST(DescriptorKnn, OnlyByteValuedFloatRowsPack) {
  EXPECT_FALSE(packDescriptors(randomDescriptors(4, 32, CV_8UC1, 14)).valid);             // Hamming rows
  EXPECT_FALSE(packDescriptors(randomDescriptors(4, 128, CV_32FC1, 15) * 0.5).valid);     // halves
  EXPECT_FALSE(packDescriptors(randomDescriptors(4, 128, CV_32FC1, 16) + 256.0).valid);  // above a byte
  cv::Mat nan = randomDescriptors(4, 128, CV_32FC1, 17);
  nan.at<float>(2, 5) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(packDescriptors(nan).valid);
}

TEST(DescriptorKnn, PackedRowsOfOtherDescriptorsAreErrors) {
  const cv::Mat a = randomDescriptors(8, 128, CV_32FC1, 18);
  const PackedDescriptors other = packDescriptors(randomDescriptors(9, 128, CV_32FC1, 19));
  if (!other.valid) GTEST_SKIP() << "no AVX2: rows do not pack, the float scan ignores them";
  EXPECT_THROW(twoNearestBothWays(a, a, &other, nullptr), Error);
}

TEST(DescriptorKnn, OneCandidateHasNoSecondAndPassesTheRatio) {
  const cv::Mat a = randomDescriptors(5, 128, CV_32FC1, 3);
  const cv::Mat b = randomDescriptors(1, 128, CV_32FC1, 4);
  const TwoNearestBothWays nn = twoNearestBothWays(a, b);
  for (const TwoNearest& t : nn.forward) {
    EXPECT_EQ(t.best, 0);
    EXPECT_TRUE(std::isinf(t.d2));
    EXPECT_TRUE(t.passesRatio(0.8));
  }
}

TEST(DescriptorKnn, IdenticalRowsAreAtDistanceZeroAndFailTheRatioWhenDuplicated) {
  cv::Mat a = randomDescriptors(3, 32, CV_8UC1, 5);
  cv::Mat b;
  cv::vconcat(a, a.row(1), b);  // row 1 appears twice in b
  const TwoNearestBothWays nn = twoNearestBothWays(a, b);
  EXPECT_EQ(nn.forward[0].best, 0);
  EXPECT_EQ(nn.forward[0].d1, 0.0f);
  EXPECT_EQ(nn.forward[1].best, 1);  // the lower index of the tie
  EXPECT_FALSE(nn.forward[1].passesRatio(0.8));
}

TEST(DescriptorKnn, EmptyInputsGiveNoNeighbours) {
  const cv::Mat a = randomDescriptors(4, 128, CV_32FC1, 6);
  const TwoNearestBothWays nn = twoNearestBothWays(a, cv::Mat(0, 128, CV_32FC1));
  ASSERT_EQ(nn.forward.size(), 4u);
  EXPECT_TRUE(nn.backward.empty());
  for (const TwoNearest& t : nn.forward) EXPECT_FALSE(t.passesRatio(0.8));
}

TEST(DescriptorKnn, MismatchedDescriptorsAreErrors) {
  const cv::Mat sift = randomDescriptors(4, 128, CV_32FC1, 7);
  const cv::Mat orb = randomDescriptors(4, 32, CV_8UC1, 8);
  EXPECT_THROW(twoNearestBothWays(sift, orb), Error);
  EXPECT_THROW(twoNearestBothWays(sift, randomDescriptors(4, 64, CV_32FC1, 9)), Error);
  EXPECT_THROW(twoNearestBothWays(cv::Mat(4, 8, CV_64FC1), cv::Mat(4, 8, CV_64FC1)), Error);
}

}  // namespace
}  // namespace tango::perception
