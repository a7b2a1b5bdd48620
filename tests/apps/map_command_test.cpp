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

// The `tango` binary: test::tangoExe() when TANGO_BINARY_DIR is set, else found beside
// this test program (build/tests/apps_tests → build/bin/tango). CTest currently passes
// TANGO_BINARY_DIR as a separate property instead of an environment variable
// (cmake/TangoStage.cmake joins the two ENVIRONMENT entries with an unescaped ';').
std::string tangoBinary() {
  if (std::getenv("TANGO_BINARY_DIR")) return test::tangoExe();
  return (fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "bin" / "tango").string();
}

// Runs a shell command; returns its exit status and fills `output` (stdout + stderr).
int run(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
  ASSERT_EQ(run(tangoBinary() + " map build --episode " + episode.string() + " --out " + (dir / "map").string() +
                    " --perception gt",
                out),
            0)
      << out;
  const topomap::TopoMap map = topomap::loadMap(dir / "map");
  EXPECT_EQ(map.imageCount(), 12);
  EXPECT_TRUE(map.meta.goal_node.has_value());
  EXPECT_EQ(map.meta.perception.segmenter, "gt");
  ASSERT_EQ(run(tangoBinary() + " map show " + (dir / "map").string() + " --out " + (dir / "map.png").string(), out),
            0)
      << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "map.png"));
  EXPECT_GT(fs::file_size(dir / "map.png"), 1000u);
}

TEST(MapCommand, FailsWithOneLineOnBadInput) {
  const fs::path dir = test::tempDir("cli_bad");
  std::string out;
  EXPECT_EQ(run(tangoBinary() + " map build --episode " + (dir / "nope").string() + " --out " +
                    (dir / "map").string(),
                out),
            1);
  EXPECT_NE(out.find("tango: error:"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "map"));
  fs::create_directories(dir / "broken");
  test::writeBytes(dir / "broken" / "map.json", "{}");
  EXPECT_EQ(run(tangoBinary() + " map show " + (dir / "broken").string() + " --out " + (dir / "x.png").string(),
                out),
            1);
  EXPECT_NE(out.find("not a tango map"), std::string::npos) << out;
  // An unknown perception preset is refused by the argument parser.
  EXPECT_NE(run(tangoBinary() + " map build --episode x --out y --perception magic", out), 0);
}

}  // namespace
}  // namespace tango
