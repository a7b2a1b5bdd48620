// How the `tango` binary reports failures: a user error is exactly one "tango: error:"
// line and exit 1, whatever the command and whatever went wrong (issue 15's classes).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

void expectUserError(const std::string& args, const std::string& needle) {
  const test::CommandRun r = test::runTango(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
  EXPECT_EQ(r.output.rfind("tango: error: ", 0), 0u) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << args << "\n" << r.output;
}

// Before: CLI11 read "-1" for an unsigned option as 2^64 - 1, "010" as 8 and took "nan".
TEST(CliErrors, NumericOptionsAreCheckedBeforeConversion) {
  const fs::path dir = test::tempDir("numbers");
  const std::string out = " --out " + (dir / "x").string();
  expectUserError("dataset make --houses 1 --seed -1" + out, "expected a non-negative decimal integer");
  expectUserError("dataset make --houses 010" + out, "without leading zeros");
  expectUserError("dataset make --houses 0x10" + out, "decimal integer");
  expectUserError("render --house 1 --yaw nan --out " + (dir / "r.png").string(), "expected a finite number");
  expectUserError("render --house -1 --out " + (dir / "r.png").string(), "non-negative");
  expectUserError("eval --generate 1 --seed -5" + out, "non-negative");
}

// Before: these escaped as std::filesystem or yaml-cpp exceptions ("internal error", exit 2)
// or were silently accepted.
TEST(CliErrors, PathsConfigsAndOverrides) {
  const fs::path dir = test::tempDir("paths");
  test::writeBytes(dir / "file", "x");
  expectUserError("map build --episode " + dir.string() + " --out " + (dir / "file").string(), "is not a folder");
  expectUserError("config show --config " + dir.string(), "it is a folder");
  expectUserError("config show --config /dev/zero", "not a regular file");
  expectUserError("config show --set 'max_steps=5\nthreads: 3'", "max_steps");
  expectUserError("config show --set controllers=[[robohop]]", "controllers");
  test::writeBytes(dir / "list.yaml", "max_steps: [1, 2]\n");
  expectUserError("config show --config " + (dir / "list.yaml").string(), "max_steps");
  test::writeBytes(dir / "key.yaml", "? [a, b]\n: 1\n");
  expectUserError("config show --config " + (dir / "key.yaml").string(), "expected a name");
  // 100 kB: Linux passes at most 128 KiB in one argument (the shell gets the whole line).
  expectUserError("dataset check " + std::string(100000, 'x'), "File name too long");
  expectUserError("render --house 1 --out " + (dir / "file" / "r.png").string(), "file");
}

TEST(CliErrors, ArgumentParserErrorsAreOneLineToo) {
  expectUserError("fly", "unknown command 'fly'");
  expectUserError("render --house 1", "--out");
  expectUserError("render --house 1 --out x.png --colour red", "--colour");
  const test::CommandRun help = test::runTango("render --help");
  EXPECT_EQ(help.exit_code, 0);
}

// Before: `eval --generate` reused an OUT/dataset made with another N or --seed.
TEST(CliErrors, EvalGenerateRefusesADatasetOfOtherSettings) {
  const fs::path dir = test::tempDir("generate");
  const std::string small = " --episodes-per-house 1 -q --max-steps 2 --controllers robohop --goal-source gt-metric "
                            "--difficulty easy --no-pictures --out " + (dir / "out").string();
  const test::CommandRun made = test::runTango("eval --generate 1 --seed 3" + small);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  expectUserError("eval --generate 2 --seed 3" + small, "was made with other settings (houses 1, episodes per scene 1, seed 3)");
  expectUserError("eval --generate 1 --seed 4" + small, "seed 4");
  EXPECT_EQ(test::runTango("eval --generate 1 --seed 3" + small).exit_code, 0);  // same settings: resumed
}

}  // namespace
}  // namespace tango
