#include <gtest/gtest.h>

#include <string>

#include "test_util.hpp"

namespace tango {
namespace {

// Every tree prints with its defaults and a comment per key; --set reaches it.
TEST(ConfigCommand, ShowsEveryTreeWithDefaultsAndMeanings) {
  // One key of each tree with its in-class default (500 steps, 36 houses as the paper's 36
  // scenes, window 3, the classical preset, 0.05 m per step, arrived within 1 m as the
  // benchmark's success radius) and the start of its meaning.
  const std::pair<const char*, const char*> trees[] = {
      {"eval", "max_steps: 500  # step budget per episode"},
      {"dataset", "houses: 36  # houses in the dataset"},
      {"map", "window: 3  # inter-image matching window"},
      {"perception", "segmenter: classical"},
      {"controller", "v_m: 0.05  # forward displacement per step on a TANGO path"},
      {"navigator", "arrive_distance_m: 1  # arrived when the goal object is this close"},
  };
  for (const auto& [tree, line] : trees) {
    const test::CommandRun r = test::runTango(std::string("config show ") + tree);
    EXPECT_EQ(r.exit_code, 0) << tree << ": " << r.output;
    EXPECT_NE(r.output.find(std::string("# tango config show ") + tree + ": the settings of "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(line), std::string::npos) << tree << ": " << r.output;
  }
  EXPECT_NE(test::runTango("config show controller --set fallback.tau=7").output.find("tau: 7"), std::string::npos);
  EXPECT_NE(test::runTango("config show perception --perception gt").output.find("segmenter: gt"), std::string::npos);
}

TEST(ConfigCommand, NamesBadInput) {
  test::expectCommandError(test::runTango("config show datset"),
                           "unknown settings tree 'datset'; did you mean 'dataset'? (trees: eval, dataset");
  test::expectCommandError(test::runTango("config show --set tango.fallback.tau=-1"),
                           "tango.fallback.tau = -1: expected in [0, 100]");
  test::expectCommandError(test::runTango("config show controller --set fallback.tau=-1"),
                           "fallback.tau = -1: expected in [0, 100]");
  test::expectCommandError(test::runTango("config show dataset --config /nonexistent.yaml"), "/nonexistent.yaml");
  test::expectCommandError(test::runTango("config show navigator --set velocity.max_linear_m_s=0"),
                           "velocity.max_linear_m_s = 0: expected in (0, 10]");
}

}  // namespace
}  // namespace tango
