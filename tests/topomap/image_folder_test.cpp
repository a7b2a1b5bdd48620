// Teach runs from one's own frames: natural order, any size, missing frames are errors.
#include "topomap/image_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango::topomap {
namespace {
namespace fs = std::filesystem;

// Frame k is filled with grey level 10·k, so the order of the loaded frames is visible.
void writeFrames(const fs::path& dir, std::initializer_list<int> numbers, cv::Size size = {96, 64}) {
  for (int k : numbers) writeImageAtomic(dir / ("frame_" + std::to_string(k) + ".png"), cv::Mat(size, CV_8UC3, cv::Scalar::all(10 * k)));
}

std::string errorOf(const fs::path& images, const fs::path& depth = {}) {
  try {
    loadImageFolder(images, depth, {});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LoadImageFolder, FramesInNaturalOrderAtAnySize) {
  const fs::path dir = test::tempDir("own");
  writeFrames(dir / "rgb", {10, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8, 11}, {96, 64});
  const TeachRun run = loadImageFolder(dir / "rgb", {}, {});
  ASSERT_EQ(run.frames.size(), 12u);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(run.frames[k].rgb.at<cv::Vec3b>(0, 0)[0], 10 * k) << k;  // frame_9 before frame_10
  EXPECT_EQ(run.camera.width, 96);
  EXPECT_EQ(run.camera.height, 64);
  EXPECT_EQ(run.camera.hfov_deg, CameraConfig{}.hfov_deg);
  EXPECT_TRUE(run.frames[0].depth.empty());
}

TEST(LoadImageFolder, DepthOfTheSameNamesAndTheCameraFromIntrinsics) {
  const fs::path dir = test::tempDir("depth");
  writeFrames(dir / "rgb", {0, 1, 2});
  for (int k : {0, 1, 2}) writeImageAtomic(dir / "depth" / ("frame_" + std::to_string(k) + ".png"), cv::Mat(64, 96, CV_16UC1, cv::Scalar(1000 * (k + 1))));
  ImageFolderCamera camera;
  camera.fx = 48.0, camera.fy = 48.0, camera.cx = 47.5, camera.cy = 31.5;
  const TeachRun run = loadImageFolder(dir / "rgb", dir / "depth", camera);
  EXPECT_FLOAT_EQ(run.frames[2].depth.at<float>(5, 5), 3.f);  // 3000 mm
  EXPECT_NEAR(run.camera.hfov_deg, 90.0, 1e-9);  // fx = W/2: 2·atan(1) = 90°
  camera = {};
  camera.hfov_deg = 70.0;
  EXPECT_EQ(loadImageFolder(dir / "rgb", {}, camera).camera.hfov_deg, 70.0);
  camera.hfov_deg = 200.0;
  EXPECT_THROW(loadImageFolder(dir / "rgb", {}, camera), Error);
}

TEST(LoadImageFolder, MissingOrUnreadableFramesAreErrorsNeverAShorterRun) {
  const fs::path dir = test::tempDir("bad");
  writeFrames(dir / "gap", {0, 1, 2, 4, 5});
  EXPECT_NE(errorOf(dir / "gap").find("frame_3.png is missing"), std::string::npos) << errorOf(dir / "gap");
  writeFrames(dir / "broken", {0, 1, 2});
  test::writeBytes(dir / "broken" / "frame_3.png", "truncated");
  EXPECT_NE(errorOf(dir / "broken").find("frame_3.png"), std::string::npos) << errorOf(dir / "broken");
  writeFrames(dir / "sizes", {0, 1});
  writeFrames(dir / "sizes", {2}, {80, 64});
  EXPECT_NE(errorOf(dir / "sizes").find("one camera per run"), std::string::npos) << errorOf(dir / "sizes");
  writeFrames(dir / "nodepth", {0, 1, 2});
  fs::create_directories(dir / "d");
  writeNpy(dir / "d" / "frame_0.npy", cv::Mat(64, 96, CV_32FC1, cv::Scalar(1.f)));
  writeNpy(dir / "d" / "frame_1.npy", cv::Mat(64, 96, CV_32FC1, cv::Scalar(1.f)));
  EXPECT_NE(errorOf(dir / "nodepth", dir / "d").find("frame_2"), std::string::npos) << errorOf(dir / "nodepth", dir / "d");
  writeNpy(dir / "d" / "frame_2.npy", cv::Mat(32, 96, CV_32FC1, cv::Scalar(1.f)));
  EXPECT_NE(errorOf(dir / "nodepth", dir / "d").find("frame_2.npy' is 96x32"), std::string::npos);
  EXPECT_NE(errorOf(dir / "none").find("no such folder"), std::string::npos);
  EXPECT_NE(errorOf(dir / "nodepth", dir / "nowhere").find("no such folder"), std::string::npos);
}

}  // namespace
}  // namespace tango::topomap
