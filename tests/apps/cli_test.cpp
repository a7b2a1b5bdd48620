#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tango
