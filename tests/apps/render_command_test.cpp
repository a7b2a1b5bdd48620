// `tango render` through the built executable.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/atomic_file.hpp"
#include "test_util.hpp"

namespace tango {
namespace {

using test::CommandRun;
using test::runTango;

TEST(RenderCommand, WritesAPanelOfThreeImages) {
  const auto dir = test::tempDir("out");
  const auto png = dir / "panel.png";
  const CommandRun r = runTango("render --house 3 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat panel = readImage(png);
  EXPECT_EQ(panel.cols, 3 * 320);  // rgb | depth | instances
  EXPECT_EQ(panel.rows, 240);
  EXPECT_EQ(panel.channels(), 3);
}

TEST(RenderCommand, TakesPoseAndCameraOptions) {
  const auto dir = test::tempDir("out");
  const auto png = dir / "view.png";
  const CommandRun r = runTango("render --house 3 --x 0.5 --z -0.5 --yaw 45 --camera-height 1.31 --hfov 90 --width 160 "
                         "--height 120 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat panel = readImage(png);
  EXPECT_EQ(panel.cols, 3 * 160);
  EXPECT_EQ(panel.rows, 120);
}

// The camera and renderer settings through --set and --config; the camera flags win.
TEST(RenderCommand, TakesConfigAndSet) {
  const auto dir = test::tempDir("out");
  const auto png = dir / "view.png";
  test::writeBytes(dir / "render.yaml", "camera:\n  width: 200\n  height: 100\n");
  CommandRun r = runTango("render --house 3 --config " + (dir / "render.yaml").string() +
                          " --set camera.width=120 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readImage(png).cols, 3 * 120);
  EXPECT_EQ(readImage(png).rows, 100);
  r = runTango("render --house 3 --set camera.width=120 --width 64 --height 48 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readImage(png).cols, 3 * 64);
  test::expectCommandError(runTango("render --house 3 --set render.ambient=-1 --out " + png.string()),
                           "render.ambient");
  test::expectCommandError(runTango("render --house 3 --set camera.wdth=1 --out " + png.string()),
                           "did you mean 'width'?");
}

TEST(RenderCommand, WritesATopDownView) {
  const auto dir = test::tempDir("out");
  const auto png = dir / "top.png";
  const CommandRun r = runTango("render --house 3 --topdown --resolution 0.05 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat top = readImage(png);
  EXPECT_GT(top.cols, 100);  // a house is at least 45 m² (>= 6.7 m a side at 5 cm/px)
  EXPECT_GT(top.rows, 50);
}

TEST(RenderCommand, FailsCleanlyOnBadArguments) {
  const auto dir = test::tempDir("out");
  const std::string out = (dir / "x.png").string();
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : {Case{"--house 3 --hfov 0 --out " + out, "hfov"},
                        Case{"--house 3 --camera-height -1 --out " + out, "height_m"},
                        Case{"--house 3 --x 1 --out " + out, "--z"},
                        Case{"--house 3 --out " + (dir / "x.jpg").string(), ".png"},
                        Case{"--house 3 --topdown --resolution 0 --out " + out, "resolution"},
                        Case{"--house abc --out " + out, "house"},
                        Case{"--out " + out, "house"}}) {
    const CommandRun r = runTango("render " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // nothing half-written
}

}  // namespace
}  // namespace tango
