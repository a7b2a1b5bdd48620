// `tango map build` / `tango map show` through the binary, on a generated episode.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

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
  EXPECT_EQ(map.meta.perception.segmenter, "gt");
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

}  // namespace
}  // namespace tango
