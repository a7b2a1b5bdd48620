#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "core/version.hpp"
#include "test_util.hpp"

namespace tango {
namespace {

TEST(Version, IsTheProjectVersionOfTheTopLevelCMakeLists) {
  const std::string cmake = test::readBytes(test::sourceDir() / "CMakeLists.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(tango VERSION ([0-9.]+))")));
  EXPECT_EQ(core::version(), m[1].str());
}

TEST(Version, CommitIsShortHexOrUnknown) {
  const std::string commit(core::gitCommit());
  // git's --short is at least 4 hex digits (7 by default, more when ambiguous).
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{4,40}"))) << commit;
}

}  // namespace
}  // namespace tango
