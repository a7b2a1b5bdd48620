#include "nav/nav_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <limits>

#include "core/error.hpp"

namespace tango::nav {
namespace {

NavFrame frame(int rows = 4, int cols = 6) {
  NavFrame f;
  f.image = cv::Mat(rows, cols, CV_8UC3, cv::Scalar(10, 20, 30));
  return f;
}

std::string errorOf(const NavFrame& f) {
  try {
    frameObservation(f);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FrameObservation, ColourOrderIsDeclared) {
  NavFrame f = frame();
  EXPECT_EQ(frameObservation(f).rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(frameObservation(f).rgb.data, f.image.data);  // RGB is used in place
  f.color = ColorOrder::kBgr;
  EXPECT_EQ(frameObservation(f).rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  f.image = cv::Mat(4, 6, CV_8UC4, cv::Scalar(10, 20, 30, 255));  // alpha is dropped
  EXPECT_EQ(frameObservation(f).rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(30, 20, 10));
  f.image = cv::Mat(4, 6, CV_8UC1, cv::Scalar(77));  // a grey camera
  EXPECT_EQ(frameObservation(f).rgb.at<cv::Vec3b>(1, 1), cv::Vec3b(77, 77, 77));
  EXPECT_EQ(enumName(ColorOrder::kBgr), "bgr");
}

TEST(FrameObservation, EveryDepthEncodingBecomesMetres) {
  NavFrame f = frame();
  f.depth = cv::Mat(4, 6, CV_16UC1, cv::Scalar(1500));  // millimetres
  EXPECT_FLOAT_EQ(frameObservation(f).depth.at<float>(2, 2), 1.5f);
  f.depth = cv::Mat(4, 6, CV_64FC1, cv::Scalar(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(cv::countNonZero(frameObservation(f).depth), 0);  // NaN everywhere: no reading anywhere
  f.depth = cv::Mat(4, 6, CV_32FC1, cv::Scalar(2.f));
  f.depth.at<float>(0, 0) = std::numeric_limits<float>::infinity();
  const Observation o = frameObservation(f);
  EXPECT_EQ(o.depth.at<float>(0, 0), 0.f);
  EXPECT_EQ(o.depth.at<float>(3, 5), 2.f);
  f.depth = cv::Mat(4, 6, CV_8UC1, cv::Scalar(2));
  EXPECT_NE(errorOf(f).find("uint8 (4, 6)"), std::string::npos) << errorOf(f);
}

TEST(FrameObservation, BadFramesAreErrorsInWords) {
  NavFrame f = frame();
  f.image = cv::Mat(4, 6, CV_32FC3, cv::Scalar::all(0));
  EXPECT_NE(errorOf(f).find("float32 (4, 6, 3): expected uint8"), std::string::npos) << errorOf(f);
  f = frame();
  f.depth = cv::Mat(5, 6, CV_32FC1, cv::Scalar(1.f));
  EXPECT_NE(errorOf(f).find("depth is float32 (5, 6), the image uint8 (4, 6, 3)"), std::string::npos) << errorOf(f);
  f = frame();
  f.instances = cv::Mat(4, 6, CV_16UC1, cv::Scalar(1));
  EXPECT_NE(errorOf(f).find("uint16 (4, 6): expected int32"), std::string::npos) << errorOf(f);
  f = frame();
  f.intrinsics = Intrinsics{100, 100, 3, 2, 640, 480};
  EXPECT_NE(errorOf(f).find("intrinsics are for 640x480 images, the image is 6x4"), std::string::npos) << errorOf(f);
  f.intrinsics = Intrinsics{std::numeric_limits<double>::quiet_NaN(), 100, 3, 2, 6, 4};
  EXPECT_NE(errorOf(f).find("expected finite with fx, fy > 0"), std::string::npos) << errorOf(f);
  EXPECT_NE(errorOf(NavFrame{}).find("no image"), std::string::npos);
}

}  // namespace
}  // namespace tango::nav
