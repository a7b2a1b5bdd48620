#include "core/file_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

std::string errorOf(const fs::path& p, std::size_t max_bytes = kMaxTextFileBytes) {
  try {
    readFile(p, max_bytes);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ReadFile, ReadsRegularFilesAndSymlinksToThem) {
  const fs::path dir = test::tempDir("read");
  test::writeBytes(dir / "a.txt", std::string("abc\0def", 7));
  fs::create_symlink(dir / "a.txt", dir / "link.txt");
  EXPECT_EQ(readFile(dir / "a.txt", 7), std::string("abc\0def", 7));
  EXPECT_EQ(readFile(dir / "link.txt", 100).size(), 7u);
  test::writeBytes(dir / "empty.txt", "");
  EXPECT_EQ(readFile(dir / "empty.txt", 0), "");
}

// Before: /dev/zero (or a symlink to it) was read until memory ran out, a FIFO blocked
// forever, a folder read as empty text.
TEST(ReadFile, RefusesDevicesFifosFoldersLoopsAndOversizedFiles) {
  const fs::path dir = test::tempDir("bad");
  fs::create_symlink("/dev/zero", dir / "zero");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  fs::create_symlink(dir / "loop_b", dir / "loop_a");
  fs::create_symlink(dir / "loop_a", dir / "loop_b");
  test::writeBytes(dir / "big.txt", std::string(101, 'x'));
  EXPECT_NE(errorOf("/dev/zero").find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(dir / "zero").find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(dir / "fifo").find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(dir).find("it is a folder"), std::string::npos);
  EXPECT_NE(errorOf(dir / "loop_a").find("symbolic links"), std::string::npos);
  EXPECT_NE(errorOf(dir / "big.txt", 100).find("101 bytes, more than the 100 allowed"), std::string::npos);
  EXPECT_NE(errorOf(dir / "missing.txt").find("missing.txt' does not exist"), std::string::npos);
  EXPECT_NE(errorOf(dir / "big.txt" / "x").find("Not a directory"), std::string::npos);
  EXPECT_NE(errorOf(dir / std::string(5000, 'n')).find("File name too long"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty path"), std::string::npos);
}

TEST(ReadFile, TextReaderIsBounded) {
  // readTextFile is readFile with the 64 MiB text bound, so YAML and JSON loaders inherit it.
  EXPECT_THROW(readTextFile("/dev/zero"), Error);
  EXPECT_EQ(kMaxTextFileBytes, std::size_t{64} << 20);
}

}  // namespace
}  // namespace tango
