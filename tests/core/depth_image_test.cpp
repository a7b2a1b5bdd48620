// Every depth encoding robots use, and every "no reading" pattern.
#include "core/depth_image.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(DepthMetres, Float32WithoutGapsIsUsedInPlace) {
  cv::Mat d(4, 6, CV_32FC1, cv::Scalar(2.5f));
  d.at<float>(1, 1) = 0.f;  // 0 = no reading is already the internal encoding
  const cv::Mat m = depthMetres(d);
  EXPECT_EQ(m.data, d.data);  // no copy
}

TEST(DepthMetres, NanAndInfinitiesMeanNoReading) {
  cv::Mat d(4, 6, CV_32FC1, cv::Scalar(1.5f));
  d.at<float>(0, 0) = kNaN;
  d.at<float>(1, 2) = kInf;
  d.at<float>(2, 3) = -kInf;
  d.row(3).setTo(kNaN);  // a whole row of holes (a ROS depth image's invalid band)
  const cv::Mat m = depthMetres(d);
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_NE(m.data, d.data);  // converted, the caller's image is untouched
  EXPECT_TRUE(std::isnan(d.at<float>(0, 0)));
  EXPECT_EQ(m.at<float>(0, 0), 0.f);
  EXPECT_EQ(m.at<float>(1, 2), 0.f);
  EXPECT_EQ(m.at<float>(2, 3), 0.f);
  EXPECT_EQ(cv::countNonZero(m.row(3)), 0);
  EXPECT_EQ(m.at<float>(0, 1), 1.5f);
  // All NaN: an image without a single reading is valid input, all zero.
  EXPECT_EQ(cv::countNonZero(depthMetres(cv::Mat(3, 3, CV_32FC1, cv::Scalar(kNaN)))), 0);
}

TEST(DepthMetres, Float64MetresBecomeFloat32) {
  cv::Mat d(2, 3, CV_64FC1, cv::Scalar(0.75));
  d.at<double>(0, 2) = std::numeric_limits<double>::quiet_NaN();
  d.at<double>(1, 0) = std::numeric_limits<double>::infinity();
  const cv::Mat m = depthMetres(d);
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(m.at<float>(0, 0), 0.75f);
  EXPECT_EQ(m.at<float>(0, 2), 0.f);
  EXPECT_EQ(m.at<float>(1, 0), 0.f);
}

TEST(DepthMetres, Uint16MillimetresBecomeMetres) {
  cv::Mat d(2, 3, CV_16UC1, cv::Scalar(1234));
  d.at<std::uint16_t>(1, 1) = 0;  // no reading
  d.at<std::uint16_t>(0, 1) = 65535;
  const cv::Mat m = depthMetres(d);
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_NEAR(m.at<float>(0, 0), 1.234f, 1e-6);
  EXPECT_EQ(m.at<float>(1, 1), 0.f);
  EXPECT_NEAR(m.at<float>(0, 1), 65.535f, 1e-4);
}

TEST(DepthMetres, NegativeDepthAndOtherTypesAreErrorsNamingThem) {
  cv::Mat d(3, 4, CV_32FC1, cv::Scalar(1.f));
  d.at<float>(2, 1) = -0.5f;
  try {
    depthMetres(d, "robot");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("depth -0.5 m at row 2, col 1"), std::string::npos) << e.what();
  }
  try {
    depthMetres(cv::Mat(3, 4, CV_8UC3, cv::Scalar::all(1)));
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("uint8 (3, 4, 3)"), std::string::npos) << e.what();
  }
  try {
    depthMetres(cv::Mat(3, 4, CV_32SC1, cv::Scalar(1)));
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("int32 (3, 4)"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(depthMetres(cv::Mat()).empty());
}

TEST(ReadDepthFile, ReadsNpyPngAndTiff) {
  const auto dir = test::tempDir("depth");
  cv::Mat mm(4, 5, CV_16UC1, cv::Scalar(2000));
  writeImageAtomic(dir / "a.png", mm);
  EXPECT_FLOAT_EQ(readDepthFile(dir / "a.png").at<float>(1, 1), 2.f);
  cv::Mat m64(4, 5, CV_64FC1, cv::Scalar(std::numeric_limits<double>::quiet_NaN()));
  m64.at<double>(0, 0) = 3.0;
  writeNpy(dir / "b.npy", m64);
  const cv::Mat b = readDepthFile(dir / "b.npy");
  EXPECT_FLOAT_EQ(b.at<float>(0, 0), 3.f);
  EXPECT_EQ(b.at<float>(3, 4), 0.f);
  cv::Mat f32(4, 5, CV_32FC1, cv::Scalar(1.25f));
  ASSERT_TRUE(cv::imwrite((dir / "c.tiff").string(), f32));
  EXPECT_FLOAT_EQ(readDepthFile(dir / "c.tiff").at<float>(2, 2), 1.25f);
  writeImageAtomic(dir / "rgb.png", cv::Mat(4, 5, CV_8UC3, cv::Scalar::all(9)));
  EXPECT_THROW(readDepthFile(dir / "rgb.png"), Error);  // three channels: not depth
  EXPECT_THROW(readDepthFile(dir / "missing.npy"), Error);
}

}  // namespace
}  // namespace tango
