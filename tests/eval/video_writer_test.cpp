#include "eval/video_writer.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

// A moving square, so the encoder has real motion to code.
cv::Mat frame(int i, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(img, {4 + 3 * i, 8, 12, 12}, {0, 200, 255}, cv::FILLED);
  return img;
}

TEST(Mp4Writer, WritesH264ThatReadsBack) {
  const auto dir = test::tempDir("h264");
  const cv::Size size{95, 48};  // odd width: padded to 96 for H.264
  {
    Mp4Writer w(dir / "a.mp4", 6.0, size);
    // Debian 12's OpenCV 4.6 writes H.264 through FFmpeg (libx264): the codec this build has.
    EXPECT_EQ(w.codec(), "h264");
    for (int i = 0; i < 12; ++i) w.write(frame(i, size));
  }
  const std::string fourcc = videoFourcc(dir / "a.mp4");
  EXPECT_TRUE(fourcc == "avc1" || fourcc == "h264") << fourcc;
  cv::VideoCapture cap((dir / "a.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  cv::Mat first;
  ASSERT_TRUE(cap.read(first));
  EXPECT_EQ(first.size(), cv::Size(96, 48));
  int frames = 1;
  for (cv::Mat f; cap.read(f);) ++frames;
  EXPECT_EQ(frames, 12);
}

TEST(Mp4Writer, RejectsBadInput) {
  const auto dir = test::tempDir("bad");
  EXPECT_THROW(Mp4Writer(dir / "a.mp4", 0.0, {16, 16}), Error);
  EXPECT_THROW(Mp4Writer(dir / "a.mp4", 6.0, {0, 16}), Error);
  Mp4Writer w(dir / "b.mp4", 6.0, {16, 16});
  EXPECT_THROW(w.write(cv::Mat(8, 16, CV_8UC3)), Error);
  EXPECT_THROW(w.write(cv::Mat(16, 16, CV_8UC1)), Error);
  EXPECT_THROW(Mp4Writer(dir / "no/such/dir/c.mp4", 6.0, {16, 16}), Error);
  EXPECT_EQ(videoFourcc(dir / "missing.mp4"), "");
}

}  // namespace
}  // namespace tango::eval
