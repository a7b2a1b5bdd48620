#include "nav/frame_replay.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "nav_fixtures.hpp"
#include "test_util.hpp"

namespace tango::nav {
namespace {
namespace fs = std::filesystem;

// Frames of the generated run as a robot's camera driver writes them: BGR PNGs named
// frame_<k>.png (unpadded) and float64 depth with NaN holes.
void writeFrames(const test::NavFixture& f, const fs::path& dir, int count) {
  for (int k = 0; k < count; ++k) {
    const Observation obs = topomap::renderSyntheticView(f.run, k * f.run.config.step_px);
    cv::Mat bgr;
    cv::cvtColor(obs.rgb, bgr, cv::COLOR_RGB2BGR);
    writeImageAtomic(dir / "rgb" / ("frame_" + std::to_string(k) + ".png"), bgr);
    cv::Mat depth;
    obs.depth.convertTo(depth, CV_64F);
    depth.row(0).setTo(std::numeric_limits<double>::quiet_NaN());
    writeNpy(dir / "depth" / ("frame_" + std::to_string(k) + ".npy"), depth);
  }
}

// Folder frames carry no instance ids: the weight-free back-ends, on a map built with them.
struct ClassicalMap {
  NavigatorConfig config;
  std::shared_ptr<const NavMap> map;
};

ClassicalMap classicalMap(const test::NavFixture& f) {
  ClassicalMap c;
  c.config = test::gtTopologicalConfig(f);
  c.config.perception = perception::perceptionPreset("classical");
  const perception::PerceptionContext context{f.map->map().meta.camera, nullptr, std::nullopt};
  const auto segmenter = perception::makeSegmenter(c.config.perception, context);
  const auto matcher = perception::makeSegmentMatcher(c.config.perception, context);
  topomap::MapMetadata meta = f.map->map().meta;
  meta.perception = c.config.perception;
  c.map = std::make_shared<const NavMap>(topomap::buildMap(f.run.frames, *segmenter, *matcher, {}, meta));
  return c;
}

std::vector<nlohmann::json> readLines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(ReplayFrames, OneLinePerFrameInNaturalOrder) {
  const test::NavFixture f = test::makeNavFixture(12);
  const fs::path dir = tango::test::tempDir("replay");
  writeFrames(f, dir, 12);
  const ClassicalMap c = classicalMap(f);
  Navigator nav(c.config, c.map, NavGoal::mapNode(c.map->map().graph.firstNode(11)), {}, 0);
  ReplayOptions options;
  options.frames = dir / "rgb";
  options.depth = dir / "depth";
  options.rate_hz = 5.0;
  options.panels = true;
  int ticks = 0;
  const ReplaySummary s = replayFrames(nav, options, dir / "out", [&] { ++ticks; });
  EXPECT_EQ(s.frames, 12);
  EXPECT_EQ(ticks, 12);
  const auto lines = readLines(dir / "out" / "steps.jsonl");
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines[10].at("frame"), "frame_10.png");  // natural order: frame_10 after frame_9
  EXPECT_DOUBLE_EQ(lines[10].at("t").get<double>(), 2.0);   // 10 / 5 Hz
  EXPECT_DOUBLE_EQ(lines[10].at("dt_s").get<double>(), 0.2);
  for (const char* key : {"v_m", "yaw_rad", "linear_m_s", "angular_rad_s", "acting", "reason", "localization",
                          "image", "path_length", "arrived"})
    EXPECT_TRUE(lines[3].contains(key)) << key;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "panels" / "frame_10.png"));
  EXPECT_FALSE(lines[0].at("arrived").get<bool>());
}

TEST(ReplayFrames, AMissingDepthFileIsAnErrorAndNoStepsAreWritten) {
  const test::NavFixture f = test::makeNavFixture(6);
  const fs::path dir = tango::test::tempDir("replay_bad");
  writeFrames(f, dir, 6);
  fs::remove(dir / "depth" / "frame_4.npy");
  const ClassicalMap c = classicalMap(f);
  Navigator nav(c.config, c.map, NavGoal::mapNode(c.map->map().graph.firstNode(5)), {}, 0);
  ReplayOptions options;
  options.frames = dir / "rgb";
  options.depth = dir / "depth";
  try {
    replayFrames(nav, options, dir / "out");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_4"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "steps.jsonl"));
  options.rate_hz = 0.0;
  EXPECT_THROW(replayFrames(nav, options, dir / "out"), Error);
}

}  // namespace
}  // namespace tango::nav
