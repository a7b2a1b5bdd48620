#include "sim/isolated_call.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <thread>
#include <vector>

#include "core/error.hpp"

namespace tango::sim::detail {
namespace {

std::string errorOf(const std::function<std::string()>& work, const IsolationLimits& limits) {
  try {
    runIsolated(work, limits, "parser");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RunIsolated, ReturnsTheResultOrTheErrorOfTheChild) {
  EXPECT_EQ(runIsolated([] { return std::string(1 << 20, 'x'); }, {}, "parser").size(), 1u << 20);
  EXPECT_EQ(errorOf([]() -> std::string { fail("bad index {}", 7); }, {}), "bad index 7");
}

TEST(RunIsolated, CrashesAndHangsBecomeErrors) {
  EXPECT_NE(errorOf([]() -> std::string { std::raise(SIGSEGV); return ""; }, {}).find("crashed (signal 11"),
            std::string::npos);
  IsolationLimits quick;
  quick.timeout_s = 0.3;
  EXPECT_NE(errorOf([] { std::this_thread::sleep_for(std::chrono::seconds(30)); return std::string(); }, quick)
                .find("not finished after 0.3 s"),
            std::string::npos);
}

// Before: the child had no memory limit (a damaged Collada file grew it to 4.4 GB in 38 s).
TEST(RunIsolated, TheChildStopsAtItsMemoryLimit) {
  IsolationLimits limits;
  limits.memory_bytes = std::size_t{128} << 20;
  const auto greedy = [] {
    std::vector<std::vector<char>> blocks;
    for (int i = 0; i < 64; ++i) blocks.emplace_back(std::size_t{32} << 20, 'x');  // 2 GiB in all
    return std::string("finished");
  };
  const std::string error = errorOf(greedy, limits);
  // A plain build throws bad_alloc in the child; a sanitized one may abort it instead.
  EXPECT_TRUE(error.find("more than its 128 MiB memory limit") != std::string::npos ||
              error.find("crashed") != std::string::npos)
      << error;
  // The limit is on top of what the child inherits, so a large parent does not starve it.
  std::vector<char> parent_ballast(std::size_t{256} << 20, 'p');
  EXPECT_EQ(runIsolated([] { return std::string(std::size_t{48} << 20, 'y'); }, limits, "parser").size(),
            std::size_t{48} << 20);
}

}  // namespace
}  // namespace tango::sim::detail
