#include "core/file_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

TEST(FileLock, SecondHolderIsRefusedUntilTheFirstReleases) {
  const fs::path lock_file = test::tempDir("lock") / ".lock";
  {
    const FileLock first(lock_file, "results folder 'x'");
    try {
      const FileLock second(lock_file, "results folder 'x'");
      ADD_FAILURE() << "a second lock was granted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("results folder 'x' is in use by another tango process"),
                std::string::npos);
    }
    // Another process is refused as well.
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        const FileLock other(lock_file, "x");
        ::_exit(0);
      } catch (const Error&) {
        ::_exit(3);
      }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_EQ(WEXITSTATUS(status), 3);
  }
  EXPECT_NO_THROW(FileLock(lock_file, "x"));  // released with the first holder
}

TEST(FileLock, ADeadHolderLeavesNoStaleLock) {
  const fs::path lock_file = test::tempDir("dead") / ".lock";
  const pid_t child = ::fork();
  if (child == 0) {
    const FileLock held(lock_file, "x");
    ::_exit(0);  // no destructor runs: the kernel drops the lock, as after kill -9
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_NO_THROW(FileLock(lock_file, "x"));
}

}  // namespace
}  // namespace tango
