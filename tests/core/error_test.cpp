#include "core/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <new>
#include <system_error>

namespace tango {
namespace {

ErrorReport reportOf(const std::function<void()>& f) {
  try {
    f();
  } catch (...) {
    return describeError(std::current_exception());
  }
  return {};
}

TEST(ErrorReport, TellsUserErrorsFromBugs) {
  EXPECT_FALSE(reportOf([] { fail("x = {}: expected > 0", -1); }).internal);
  EXPECT_EQ(reportOf([] { fail("x = {}: expected > 0", -1); }).message, "x = -1: expected > 0");
  // The environment refusing a path the user gave is their input, not a bug.
  const ErrorReport fs_error = reportOf([] {
    throw std::filesystem::filesystem_error("cannot stat", "/a/loop",
                                            std::make_error_code(std::errc::too_many_symbolic_link_levels));
  });
  EXPECT_FALSE(fs_error.internal);
  EXPECT_NE(fs_error.message.find("/a/loop"), std::string::npos);
  EXPECT_FALSE(reportOf([] { throw std::bad_alloc(); }).internal);
  EXPECT_EQ(reportOf([] { throw std::bad_alloc(); }).message, "out of memory");
  // Invariants, other library exceptions and unknown types are bugs (the CLI exits 70).
  EXPECT_TRUE(reportOf([] { invariant(false, "graph has {} nodes", 3); }).internal);
  EXPECT_THROW(invariant(false, "x"), InternalError);
  EXPECT_NO_THROW(invariant(true, "x"));
  EXPECT_TRUE(reportOf([] { throw std::out_of_range("vector::at"); }).internal);
  EXPECT_TRUE(reportOf([] { throw 42; }).internal);
  EXPECT_EQ(kExitUserError, 1);
  EXPECT_EQ(kExitInternalError, 70);  // EX_SOFTWARE of sysexits.h
}

}  // namespace
}  // namespace tango
