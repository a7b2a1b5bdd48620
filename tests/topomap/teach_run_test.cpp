#include "topomap/teach_run.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "test_util.hpp"
#include "topomap/synthetic_teach_run.hpp"

namespace tango::topomap {
namespace {
namespace fs = std::filesystem;

TeachRun syntheticRun(int images) {
  SyntheticTeachConfig c;
  c.image_count = images;
  const auto s = makeSyntheticTeachRun(c);
  TeachRun run;
  run.frames = s.frames;
  run.goal_instance_id = s.goal_instance_id;
  return run;
}

TEST(TeachRun, SaveLoadRoundTripAndGoalNode) {
  const TeachRun run = syntheticRun(6);
  const fs::path dir = tango::test::tempDir("episode");
  saveTeachRun(run, dir);
  const TeachRun back = loadTeachRun(dir);
  ASSERT_EQ(back.frames.size(), 6u);
  EXPECT_EQ(back.goal_instance_id, run.goal_instance_id);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(cv::norm(back.frames[i].rgb, run.frames[i].rgb, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(back.frames[i].instances, run.frames[i].instances, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(back.frames[i].depth, run.frames[i].depth, cv::NORM_INF), 0);
  }
  const TopoMap map = buildMapForTeachRun(back, perception::perceptionPreset("gt"), {});
  ASSERT_TRUE(map.meta.goal_node.has_value());
  EXPECT_EQ(map.graph.node(*map.meta.goal_node).instance_id, *run.goal_instance_id);
  EXPECT_EQ(map.graph.node(*map.meta.goal_node).image, 5);
}

TEST(TeachRun, RejectsBrokenEpisodes) {
  const fs::path root = tango::test::tempDir("broken");
  EXPECT_THROW(loadTeachRun(root / "missing"), Error);
  fs::create_directories(root / "empty");
  EXPECT_THROW(loadTeachRun(root / "empty"), Error);
  const TeachRun run = syntheticRun(2);
  saveTeachRun(run, root / "json");
  tango::test::writeBytes(root / "json" / "episode.json", "{\"camera\": {\"width\": ");
  EXPECT_THROW(loadTeachRun(root / "json"), Error);
  saveTeachRun(run, root / "size");
  tango::test::writeBytes(root / "size" / "episode.json", "{\"camera\": {\"width\": 640, \"height\": 480}}");
  EXPECT_THROW(loadTeachRun(root / "size"), Error);
  saveTeachRun(run, root / "png");
  tango::test::writeBytes(root / "png" / "images" / "00001.png", "not a png");
  EXPECT_THROW(loadTeachRun(root / "png"), Error);
  saveTeachRun(run, root / "key");
  tango::test::writeBytes(root / "key" / "episode.json", "{\"camera\": {\"focal\": 3}}");
  EXPECT_THROW(loadTeachRun(root / "key"), Error);
}

}  // namespace
}  // namespace tango::topomap
