#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <regex>
#include <string>

#include "core/version.hpp"
#include "test_util.hpp"

namespace tango {
namespace {

TEST(Cli, VersionNamesTheProjectVersionAndCommit) {
  const test::CommandRun r = test::runTango("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "tango " + std::string(core::version()) + " (commit " + std::string(core::gitCommit()) + ")\n");
}

TEST(Cli, VersionCommitIsTheCheckedOutOne) {
  // The configure step re-runs when HEAD moves (cmake/TangoVersion.cmake): a build of this
  // checkout names its commit, not the one CMake first configured.
  FILE* pipe = ::popen(("git -C '" + test::sourceDir().string() + "' rev-parse --short HEAD 2>/dev/null").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 128> buf{};
  std::string head = std::fgets(buf.data(), buf.size(), pipe) ? buf.data() : "";
  const int status = ::pclose(pipe);
  if (status != 0 || head.empty()) GTEST_SKIP() << "not a git checkout";
  head.erase(head.find_last_not_of("\n") + 1);
  EXPECT_EQ(std::string(core::gitCommit()), head) << "rebuild after a commit: the binary names an older one";
}

}  // namespace
}  // namespace tango

namespace tango {
namespace {

// A rejected command line: exit code 106/109 is CLI11's, one "tango: error:" line.
void expectSuggestion(const std::string& args, const std::string& needle) {
  const test::CommandRun r = test::runTango(args);
  test::expectCommandError(r, needle);
}

TEST(Cli, SuggestsTheClosestCommand) {
  expectSuggestion("evla --dataset d", "unknown command 'evla' for 'tango'; did you mean 'eval'?");
  expectSuggestion("map biuld --episode e --out o", "unknown command 'biuld' for 'tango map'; did you mean 'build'?");
  expectSuggestion("dataset mkae", "did you mean 'make'?");
  // Nothing near: the valid commands instead.
  expectSuggestion("xyzzy", "unknown command 'xyzzy' for 'tango': expected one of ");
  expectSuggestion("map", "'tango map' needs a command: one of build, show");
}

TEST(Cli, SuggestsTheClosestOption) {
  expectSuggestion("eval --datset d --out o", "unknown option '--datset' for 'tango eval'; did you mean '--dataset'?");
  expectSuggestion("map build --episod e --out o", "unknown option '--episod' for 'tango map build'; did you mean '--episode'?");
  expectSuggestion("config show --confg c.yaml", "did you mean '--config'?");
  expectSuggestion("config show --verbos", "did you mean '--verbose'?");  // a top-level option, after the command
  // Values are skipped, also those that look like options and list values.
  expectSuggestion("control step --hfov -1 --dpth d.npy", "unknown option '--dpth' for 'tango control step'");
  expectSuggestion("config show --set a=1 b=2 --sett c=3", "did you mean '--set'?");
  expectSuggestion("eval --qqqqqqqq", "unknown option '--qqqqqqqq' for 'tango eval' (run 'tango eval --help' for the options)");
}

TEST(Cli, VerboseWorksBeforeAndAfterTheCommand) {
  for (const std::string args : {"-v config show", "config show -v", "config show --verbose"}) {
    const test::CommandRun r = test::runTango(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.output;
  }
}

}  // namespace
}  // namespace tango
