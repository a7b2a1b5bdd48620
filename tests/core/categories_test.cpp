#include "core/categories.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tango {
namespace {

TEST(InstanceCategories, LooksUpIdsAndCategories) {
  const InstanceCategories t({{9, "rug"}, {2, "floor"}, {5, "chair"}, {7, "floor"}});
  EXPECT_EQ(t.size(), 4u);
  ASSERT_NE(t.categoryOf(5), nullptr);
  EXPECT_EQ(*t.categoryOf(5), "chair");
  EXPECT_EQ(t.categoryOf(6), nullptr);
  EXPECT_EQ(t.idsOf(traversableCategories()), (std::vector<std::uint32_t>{2, 7, 9}));  // ascending
  EXPECT_TRUE(t.idsOf(badGoalCategories()).empty());
  EXPECT_TRUE(InstanceCategories().empty());
}

TEST(InstanceCategories, RefusesIdZeroAndRepeatedIds) {
  EXPECT_THROW(InstanceCategories({{0, "floor"}}), Error);  // 0 means "no instance" in instance images
  EXPECT_THROW(InstanceCategories({{3, "floor"}, {3, "rug"}}), Error);
}

}  // namespace
}  // namespace tango
