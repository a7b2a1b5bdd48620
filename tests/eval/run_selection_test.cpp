#include "eval/run_selection.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

TEST(RunSelection, ParsesListsAndFiles) {
  EXPECT_EQ(parseEpisodeList("a, b,c"), (std::vector<std::string>{"a", "b", "c"}));
  const auto dir = test::tempDir("list");
  test::writeBytes(dir / "ids.txt", "# failures of run 3\nh0_ep00\n\n  h1_ep01 \n");
  EXPECT_EQ(parseEpisodeList("@" + (dir / "ids.txt").string()), (std::vector<std::string>{"h0_ep00", "h1_ep01"}));
  EXPECT_THROW(parseEpisodeList(""), Error);
  EXPECT_THROW(parseEpisodeList(" , "), Error);
  EXPECT_THROW(parseEpisodeList("a,a"), Error);
  EXPECT_THROW(parseEpisodeList("@" + (dir / "missing.txt").string()), Error);
}

TEST(RunSelection, WantsListedEpisodesAndNamesUnknownOnes) {
  RunSelection all;
  EXPECT_TRUE(all.wants("anything"));
  RunSelection some{{"a", "c"}, {}};
  EXPECT_TRUE(some.wants("c"));
  EXPECT_FALSE(some.wants("b"));
  EXPECT_NO_THROW(some.requireKnown({"a", "b", "c"}));
  try {
    some.requireKnown({"a", "b"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'c'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tango::eval
