#include <gtest/gtest.h>

#include "core/suggest.hpp"

namespace tango {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(core::editDistance("", ""), 0);
  EXPECT_EQ(core::editDistance("", "abc"), 3);
  EXPECT_EQ(core::editDistance("eval", "eval"), 0);
  EXPECT_EQ(core::editDistance("evla", "eval"), 1);        // one swap
  EXPECT_EQ(core::editDistance("datset", "dataset"), 1);   // one insertion
  EXPECT_EQ(core::editDistance("buildd", "build"), 1);     // one deletion
  EXPECT_EQ(core::editDistance("kitten", "sitting"), 3);   // the textbook example
  EXPECT_EQ(core::editDistance("ca", "abc"), 3);           // OSA: no edit of a swapped pair
}

TEST(ClosestName, FindsTyposButNotUnrelatedWords) {
  const std::vector<std::string> commands = {"config", "control", "dataset", "demo", "eval", "map"};
  EXPECT_EQ(core::closestName("evla", commands), "eval");
  EXPECT_EQ(core::closestName("confg", commands), "config");
  EXPECT_EQ(core::closestName("datset", commands), "dataset");
  EXPECT_EQ(core::closestName("xyzzy", commands), std::nullopt);
  EXPECT_EQ(core::closestName("", commands), std::nullopt);  // 1 edit allowed, every name is longer
  EXPECT_EQ(core::closestName("eval", {}), std::nullopt);
  // "contol" is 1 edit from "control" and 3 from "config".
  EXPECT_EQ(core::closestName("contol", commands), "control");
  // Ties go to the earlier candidate: "dmo" is one edit from both.
  EXPECT_EQ(core::closestName("dmo", {"demo", "dom"}), "demo");
  EXPECT_EQ(core::didYouMean("mpa", commands), "; did you mean 'map'?");
  EXPECT_EQ(core::didYouMean("zzzzzz", commands), "");
}

}  // namespace
}  // namespace tango
