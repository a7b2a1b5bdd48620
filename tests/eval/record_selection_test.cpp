#include "eval/record_selection.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tango::eval {
namespace {

TEST(RecordSelection, ParsesTheThreeForms) {
  const RecordSelection n = parseRecordSelection("2");
  EXPECT_EQ(n.first_episodes, 2);
  EXPECT_TRUE(n.recordsUpfront("any", 1));
  EXPECT_FALSE(n.recordsUpfront("any", 2));  // ranks 0 and 1 are the first two
  const RecordSelection ids = parseRecordSelection("h1_ep00,h2_ep01");
  EXPECT_TRUE(ids.recordsUpfront("h2_ep01", 40));
  EXPECT_FALSE(ids.recordsUpfront("h3_ep00", 0));
  const RecordSelection f = parseRecordSelection("failures");
  EXPECT_TRUE(f.failures);
  EXPECT_FALSE(f.recordsUpfront("h1_ep00", 0));  // only after a run has failed
}

TEST(RecordSelection, RejectsBadText) {
  EXPECT_THROW(parseRecordSelection(""), Error);
  EXPECT_THROW(parseRecordSelection("-1"), Error);
  EXPECT_THROW(parseRecordSelection("a,a"), Error);
  EXPECT_THROW(parseRecordSelection(","), Error);
}

}  // namespace
}  // namespace tango::eval
