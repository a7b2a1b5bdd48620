// `tango control step` end to end: saved inputs in, summary out, clear errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "control/test_scene.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango::control {
namespace {

struct CliResult {
  int code;
  std::string out;
};

// The tango binary: from TANGO_BINARY_DIR when set, else beside this test's build folder
// (ctest's discovered tests currently receive only the first of the two environment
// variables set in cmake/TangoStage.cmake: the list separator is lost).
std::string exe() {
  if (std::getenv("TANGO_BINARY_DIR")) return tango::test::tangoExe();
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  return (self.parent_path().parent_path() / "bin" / "tango").string();
}

CliResult run(const std::string& args) {
  const std::string cmd = exe() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

std::filesystem::path saveScene(const std::string& name, bool reference) {
  const auto dir = tango::test::tempDir(name);
  CameraConfig cam;
  cam.reference_intrinsics = reference;
  test::Scene s;
  s.boxes = {{-0.8, 0.1, 1.0, 1.3, 0.6}, {0.0, 0.12, 3.0, 3.2, 2.0, 0.0f}};
  test::Frame f = test::render(s, Intrinsics::fromConfig(cam));
  test::jitterDepth(f, 1e-4, 3);
  writeNpy(dir / "depth.npy", f.depth);
  writeNpy(dir / "trav.npy", f.traversable);
  writeNpy(dir / "goal.npy", f.goal_mask);
  return dir;
}

std::string inputs(const std::filesystem::path& d) {
  return "--depth " + (d / "depth.npy").string() + " --traversable " + (d / "trav.npy").string() + " --goal-mask " +
         (d / "goal.npy").string();
}

TEST(ControlCli, StepPrintsJsonAndWritesThePicture) {
  const auto d = saveScene("json", true);
  const CliResult r = run("control step " + inputs(d) + " --reference-compat --json --picture " + (d / "step.png").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["acting"], "tango");
  EXPECT_GT(j["command"]["yaw_rad"].get<double>(), 0.0);  // obstacle ahead-left → right
  EXPECT_TRUE(j["tango"]["reference_compat"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(d / "step.png"));
}

TEST(ControlCli, TextSummaryAndNoSwitch) {
  const auto d = saveScene("text", false);
  CliResult r = run("control step " + inputs(d));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("controller: tango"), std::string::npos) << r.out;
  r = run("control step " + inputs(d) + " --no-switch --set bev.robot_height_m=0.8 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["auto_switch"].get<bool>());
}

TEST(ControlCli, BadInputIsOneClearLine) {
  const auto d = saveScene("bad", false);
  cv::Mat depth = readNpy(d / "depth.npy");
  depth.at<float>(3, 4) = -1.f;
  writeNpy(d / "neg.npy", depth);
  CliResult r = run("control step --depth " + (d / "neg.npy").string() + " --traversable " + (d / "trav.npy").string() +
              " --goal-mask " + (d / "goal.npy").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("depth at (row 3, col 4) = -1"), std::string::npos) << r.out;
  r = run("control step --depth " + (d / "missing.npy").string() + " --traversable " + (d / "trav.npy").string() +
          " --goal-mask " + (d / "goal.npy").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("missing.npy"), std::string::npos) << r.out;
  r = run("control step " + inputs(d) + " --set bev.nope=1");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("nope"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tango::control
