#include "core/frame_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

void writeFrame(const fs::path& p) { writeImageAtomic(p, cv::Mat(6, 8, CV_8UC3, cv::Scalar(10, 20, 30))); }

std::vector<std::string> names(const std::vector<fs::path>& files) {
  std::vector<std::string> out;
  for (const auto& f : files) out.push_back(f.filename().string());
  return out;
}

TEST(NaturalLess, OrdersNumbersByValue) {
  EXPECT_TRUE(naturalLess("frame_9.png", "frame_10.png"));
  EXPECT_FALSE(naturalLess("frame_10.png", "frame_9.png"));
  EXPECT_TRUE(naturalLess("a2b3", "a2b10"));
  EXPECT_TRUE(naturalLess("img1", "img1a"));
  EXPECT_TRUE(naturalLess("x007", "x7"));  // equal values: more leading zeros first
  EXPECT_FALSE(naturalLess("same", "same"));
  std::vector<std::string> v{"f10", "f2", "f1", "f100", "f20"};
  std::sort(v.begin(), v.end(), naturalLess);
  EXPECT_EQ(v, (std::vector<std::string>{"f1", "f2", "f10", "f20", "f100"}));
}

TEST(ListFrameFiles, NaturalOrderOfImagesOnly) {
  const auto dir = test::tempDir("frames");
  for (int i : {0, 1, 2, 9, 10, 11, 3, 4, 5, 6, 7, 8}) writeFrame(dir / ("frame_" + std::to_string(i) + ".png"));
  test::writeBytes(dir / "notes.txt", "not a frame");
  const auto files = listFrameFiles(dir);
  ASSERT_EQ(files.size(), 12u);  // notes.txt is ignored
  EXPECT_EQ(files[9].filename(), "frame_9.png");
  EXPECT_EQ(files[10].filename(), "frame_10.png");  // a plain sort would put frame_10 after frame_1
}

TEST(ListFrameFiles, AGapInTheNumberingNamesTheMissingFrame) {
  const auto dir = test::tempDir("gap");
  for (int i : {1, 2, 3, 5, 6}) writeFrame(dir / ("img" + std::to_string(i) + ".jpg"));
  try {
    listFrameFiles(dir);
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("img4.jpg is missing"), std::string::npos) << e.what();
  }
  // Zero-padded names keep their padding in the message.
  const auto padded = test::tempDir("padded");
  for (int i : {0, 1, 3}) writeFrame(padded / fmt::format("{:05d}.png", i));
  try {
    listFrameFiles(padded);
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("00002.png is missing"), std::string::npos) << e.what();
  }
}

TEST(ListFrameFiles, RegularStridesAndTimestampNamesAreNotGaps) {
  const auto stride = test::tempDir("stride");
  for (int i : {0, 10, 20, 30}) writeFrame(stride / ("f" + std::to_string(i) + ".png"));  // every 10th frame kept
  EXPECT_EQ(listFrameFiles(stride).size(), 4u);
  const auto stamps = test::tempDir("stamps");
  for (const char* n : {"1699000000033.png", "1699000000066.png", "1699000000100.png", "1699000000133.png"})
    writeFrame(stamps / n);  // capture times in ms: irregular steps, no counter to check
  EXPECT_EQ(names(listFrameFiles(stamps)).front(), "1699000000033.png");
}

TEST(ListFrameFiles, MissingOrEmptyFolderIsAnError) {
  const auto dir = test::tempDir("empty");
  EXPECT_THROW(listFrameFiles(dir / "nope"), Error);
  EXPECT_THROW(listFrameFiles(dir), Error);
}

TEST(DepthFileFor, FindsTheSameStemOrNamesWhatWasTried) {
  const auto dir = test::tempDir("depth");
  test::writeBytes(dir / "frame_3.npy", "x");
  EXPECT_EQ(depthFileFor(dir, "/any/frame_3.png").filename(), "frame_3.npy");
  try {
    depthFileFor(dir, "/any/frame_4.png");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_4.{npy,png,tif,tiff}"), std::string::npos) << e.what();
  }
}

TEST(ReadRgbFile, ConvertsToRgbAndRefusesOtherDepths) {
  const auto dir = test::tempDir("rgb");
  writeImageAtomic(dir / "bgr.png", cv::Mat(2, 2, CV_8UC3, cv::Scalar(10, 20, 30)));  // B, G, R on disk
  EXPECT_EQ(readRgbFile(dir / "bgr.png").at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  writeImageAtomic(dir / "grey.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(7)));
  EXPECT_EQ(readRgbFile(dir / "grey.png").at<cv::Vec3b>(1, 1), cv::Vec3b(7, 7, 7));
  writeImageAtomic(dir / "deep.png", cv::Mat(2, 2, CV_16UC1, cv::Scalar(7)));
  EXPECT_THROW(readRgbFile(dir / "deep.png"), Error);
  test::writeBytes(dir / "broken.png", "not a png");
  EXPECT_THROW(readRgbFile(dir / "broken.png"), Error);
}

}  // namespace
}  // namespace tango
