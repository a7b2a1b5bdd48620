// `tango map build` / `tango map show` through the binary, on a generated episode.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "test_util.hpp"
#include "topomap/map_io.hpp"
#include "topomap/synthetic_teach_run.hpp"
#include "topomap/teach_run.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

// Runs `tango ARGS`; returns its exit status and fills `output` (stdout + stderr).
int run(const std::string& args, std::string& output) {
  const test::CommandRun r = test::runTango(args);
  output = r.output;
  return r.exit_code;
}

fs::path makeEpisode(const fs::path& dir) {
  topomap::SyntheticTeachConfig c;
  c.image_count = 12;
  const auto s = topomap::makeSyntheticTeachRun(c);
  topomap::TeachRun run;
  run.frames = s.frames;
  run.goal_instance_id = s.goal_instance_id;
  topomap::saveTeachRun(run, dir);
  return dir;
}

TEST(MapCommand, BuildsAMapAndDrawsIt) {
  const fs::path dir = test::tempDir("cli");
  const fs::path episode = makeEpisode(dir / "episode");
  std::string out;
  ASSERT_EQ(run("map build --episode " + episode.string() + " --out " + (dir / "map").string() +
                    " --perception gt",
                out),
            0)
      << out;
  const topomap::TopoMap map = topomap::loadMap(dir / "map");
  EXPECT_EQ(map.imageCount(), 12);
  EXPECT_TRUE(map.meta.goal_node.has_value());
  EXPECT_EQ(map.meta.perception.segmenter, perception::Backend::kGt);
  ASSERT_EQ(run("map show " + (dir / "map").string() + " --out " + (dir / "map.png").string(), out),
            0)
      << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "map.png"));
  EXPECT_GT(fs::file_size(dir / "map.png"), 1000u);
}

TEST(MapCommand, FailsWithOneLineOnBadInput) {
  const fs::path dir = test::tempDir("cli_bad");
  std::string out;
  EXPECT_EQ(run("map build --episode " + (dir / "nope").string() + " --out " +
                    (dir / "map").string(),
                out),
            1);
  EXPECT_NE(out.find("tango: error:"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "map"));
  fs::create_directories(dir / "broken");
  test::writeBytes(dir / "broken" / "map.json", "{}");
  EXPECT_EQ(run("map show " + (dir / "broken").string() + " --out " + (dir / "x.png").string(),
                out),
            1);
  EXPECT_NE(out.find("not a tango map"), std::string::npos) << out;
  // An unknown perception preset is refused by the argument parser.
  EXPECT_NE(run("map build --episode x --out y --perception magic", out), 0);
}

// One's own camera frames: unpadded names (a plain sort would put frame_10 after frame_1),
// BGR PNGs and uint16 millimetre depth, at a size no benchmark uses.
fs::path writeOwnFrames(const fs::path& dir, int count) {
  topomap::SyntheticTeachConfig c;
  c.image_count = count;
  c.width = 200;
  c.height = 150;
  c.step_px = 15;
  const auto s = topomap::makeSyntheticTeachRun(c);
  for (int i = 0; i < count; ++i) {
    cv::Mat bgr, mm;
    cv::cvtColor(s.frames[i].rgb, bgr, cv::COLOR_RGB2BGR);
    writeImageAtomic(dir / "rgb" / ("frame_" + std::to_string(i) + ".png"), bgr);
    s.frames[i].depth.convertTo(mm, CV_16U, 1000.0);
    writeImageAtomic(dir / "depth" / ("frame_" + std::to_string(i) + ".png"), mm);
  }
  return dir;
}

TEST(MapCommand, BuildsFromOwnImagesInNaturalOrder) {
  const fs::path dir = writeOwnFrames(test::tempDir("own"), 12);
  std::string out;
  ASSERT_EQ(run("map build --images " + (dir / "rgb").string() + " --depth " + (dir / "depth").string() +
                    " --camera 100,100,99.5,74.5 --perception classical --quiet --out " + (dir / "map").string(),
                out),
            0)
      << out;
  const topomap::TopoMap map = topomap::loadMap(dir / "map");
  ASSERT_EQ(map.imageCount(), 12);
  EXPECT_EQ(map.meta.camera.width, 200);
  EXPECT_NEAR(map.meta.camera.hfov_deg, 90.0, 1e-9);  // fx = W/2
  EXPECT_EQ(map.meta.perception.segmenter, perception::Backend::kClassical);
  // Image 10 of the map is frame_10.png, not frame_2.png (what a plain string sort would give).
  const cv::Mat frame10 = readImage(dir / "rgb" / "frame_10.png");
  cv::Mat map10;
  cv::cvtColor(map.images.at(10), map10, cv::COLOR_RGB2BGR);
  EXPECT_EQ(cv::countNonZero(cv::Mat(map10 != frame10).reshape(1)), 0);
  // --config files and --set edit the map settings.
  test::writeBytes(dir / "map.yaml", "map:\n  window: 2\n");
  ASSERT_EQ(run("map build --images " + (dir / "rgb").string() + " --config " + (dir / "map.yaml").string() +
                    " --quiet --out " + (dir / "map2").string(),
                out),
            0)
      << out;
  EXPECT_EQ(topomap::loadMap(dir / "map2").meta.window, 2);
}

TEST(MapCommand, AMissingOrUnreadableFrameIsAnErrorNotAShorterMap) {
  const fs::path dir = writeOwnFrames(test::tempDir("own_bad"), 8);
  const std::string build = "map build --images " + (dir / "rgb").string() + " --quiet --out " + (dir / "map").string();
  std::string out;
  fs::remove(dir / "rgb" / "frame_5.png");
  EXPECT_EQ(run(build, out), 1);
  EXPECT_NE(out.find("frame_5.png is missing"), std::string::npos) << out;
  test::writeBytes(dir / "rgb" / "frame_5.png", "not a png");
  EXPECT_EQ(run(build, out), 1);
  EXPECT_NE(out.find("frame_5.png"), std::string::npos) << out;
  fs::copy_file(dir / "rgb" / "frame_4.png", dir / "rgb" / "frame_5.png", fs::copy_options::overwrite_existing);
  fs::remove(dir / "depth" / "frame_3.png");  // every frame is there, one depth file is not
  EXPECT_EQ(run(build + " --depth " + (dir / "depth").string(), out), 1);
  EXPECT_NE(out.find("frame 'frame_3.png': no depth file"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "map"));
  EXPECT_NE(run("map build --images " + (dir / "rgb").string() + " --episode x --out y", out), 0);
  EXPECT_NE(out.find("exactly one of --episode DIR or --images DIR"), std::string::npos) << out;
  EXPECT_NE(run("map build --images " + (dir / "rgb").string() + " --camera 1,2 --out y", out), 0);
}

}  // namespace
}  // namespace tango
