#include "core/image_io.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

using test::errorOf;

TEST(ImageIo, RoundTripsWhatEachFormatHolds) {
  const fs::path dir = test::tempDir("roundtrip");
  cv::Mat u16(5, 7, CV_16UC1), f32(5, 7, CV_32FC1), rgb(5, 7, CV_8UC3);
  cv::randu(u16, 0, 60000);
  cv::randu(f32, -3, 3);
  cv::randu(rgb, 0, 255);
  writeImageAtomic(dir / "a.png", u16);
  writeImageAtomic(dir / "b.tiff", f32);
  writeImageAtomic(dir / "c.png", rgb);
  EXPECT_EQ(cv::norm(readImage(dir / "a.png"), u16, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(readImage(dir / "b.tiff"), f32, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(readImage(dir / "c.png"), rgb, cv::NORM_INF), 0.0);
}

// Before: a float64 image written as .png was rounded to 8 bits without a word.
TEST(ImageIo, WriteRefusesWhatTheFormatCannotHold) {
  const fs::path dir = test::tempDir("refuse");
  const cv::Mat f64(4, 4, CV_64FC1, cv::Scalar(0.5));
  EXPECT_NE(errorOf([&] { writeImageAtomic(dir / "x.png", f64); }).find("cannot write a float64 image"),
            std::string::npos);
  EXPECT_THROW(writeImageAtomic(dir / "x.jpg", cv::Mat(4, 4, CV_16UC1, cv::Scalar(1))), Error);
  EXPECT_THROW(writeImageAtomic(dir / "x.png", cv::Mat(4, 4, CV_32SC1, cv::Scalar(1))), Error);
  EXPECT_THROW(writeImageAtomic(dir / "x.bmp", cv::Mat(4, 4, CV_8UC1, cv::Scalar(1))), Error);
  EXPECT_THROW(writeImageAtomic(dir / "x.png", cv::Mat(4, 4, CV_8UC2, cv::Scalar(1))), Error);
  EXPECT_TRUE(fs::is_empty(dir));  // nothing written
  EXPECT_NO_THROW(writeImageAtomic(dir / "x.tif", f64));
}

// Before: the PNG decoder allocated whatever the header declared.
TEST(ImageIo, DecodeChecksTheDeclaredSizeFirst) {
  const fs::path dir = test::tempDir("header");
  writeImageAtomic(dir / "small.png", cv::Mat(3, 3, CV_8UC1, cv::Scalar(7)));
  std::string png = test::readBytes(dir / "small.png");
  png.replace(16, 8, std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0", 8));  // 100000 x 100000
  EXPECT_NE(errorOf([&] { decodeImage(png, "'big.png'"); }).find("declares 100000 x 100000 pixels"),
            std::string::npos);
  png.replace(16, 8, std::string("\xff\xff\xff\xff\x00\x00\x00\x01", 8));
  EXPECT_THROW(decodeImage(png, "x"), Error);
  EXPECT_NE(errorOf([&] { decodeImage("GIF89a......", "'a.gif'"); }).find("not a PNG, JPEG or TIFF"),
            std::string::npos);
  EXPECT_THROW(decodeImage("", "x"), Error);
  EXPECT_THROW(decodeImage(std::string("\x89PNG\r\n\x1a\n", 8), "x"), Error);
  EXPECT_THROW(readImage("/dev/zero"), Error);
}

}  // namespace
}  // namespace tango
