#include "eval/recorder.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "eval/video_writer.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

// A 32x24 panel's inputs (composing them is tested in tests/nav/step_panel_test.cpp).
StepPanelInputs makeInputs() {
  StepPanelInputs in;
  in.rgb = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 200, 30));
  in.goal_mask = cv::Mat(24, 32, CV_32FC1, cv::Scalar(99.f));
  in.caption = "step 1";
  return in;
}

TEST(Recorder, WritesFramesAndReadableVideo) {
  const auto dir = test::tempDir("rec");
  {
    EpisodeRecorder rec(dir / "ep");
    for (int i = 0; i < 4; ++i) rec.add(composeStepPanel(makeInputs()));
    rec.finish();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "ep" / "frames" / "0003.png"));
  cv::VideoCapture cap((dir / "ep" / "episode.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  cv::Mat frame;
  int n = 0;
  while (cap.read(frame)) ++n;
  EXPECT_EQ(n, 4);
  // H.264, which browsers play (this build's OpenCV writes it: video_writer_test.cpp).
  const std::string fourcc = videoFourcc(dir / "ep" / "episode.mp4");
  EXPECT_TRUE(fourcc == "avc1" || fourcc == "h264") << fourcc;
}

TEST(Recorder, NothingLeftWithoutFinish) {
  const auto dir = test::tempDir("rec2");
  {
    EpisodeRecorder rec(dir / "ep");
    rec.add(composeStepPanel(makeInputs()));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "ep"));
}

}  // namespace
}  // namespace tango::eval
