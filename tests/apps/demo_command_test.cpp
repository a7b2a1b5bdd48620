// `tango demo` (what `make demo` runs), run as a user would, on the smallest benchmark.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

const std::string kSmall = "demo --houses 1 --episodes-per-house 1 --threads 1 --out ";

TEST(DemoCommand, RunsEndToEndAndARerunStartsFresh) {
  const fs::path out = test::tempDir("demo");
  const test::CommandRun first = test::runTango(kSmall + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("| robohop | gt-metric | easy |"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("| tango | gt-metric | hard |"), std::string::npos) << first.output;
  for (const char* f : {"eval/summary.md", "eval/summary.png", "eval/results.jsonl", "dataset/dataset.json"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  const std::string summary = test::readBytes(out / "eval" / "summary.md");
  // Leftovers of an earlier demo (another tango version, other options) must not be reused.
  test::writeBytes(out / "eval" / "stale.txt", "from an earlier run");
  test::writeBytes(out / "dataset" / "stale.txt", "from an earlier run");
  const test::CommandRun second = test::runTango(kSmall + out.string());
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_FALSE(fs::exists(out / "eval" / "stale.txt"));
  EXPECT_FALSE(fs::exists(out / "dataset" / "stale.txt"));
  EXPECT_EQ(test::readBytes(out / "eval" / "summary.md"), summary);  // regenerated, same results
  EXPECT_NE(second.output.find("[1/2] generating"), std::string::npos) << second.output;
}

TEST(DemoCommand, RefusesToReplaceAFolderItDidNotWrite) {
  const fs::path out = test::tempDir("demo");
  fs::create_directories(out / "dataset");
  test::writeBytes(out / "dataset" / "thesis.tex", "not a demo's");
  const test::CommandRun r = test::runTango(kSmall + out.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tango: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tango did not write"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "dataset" / "thesis.tex"));
}

}  // namespace
}  // namespace tango
