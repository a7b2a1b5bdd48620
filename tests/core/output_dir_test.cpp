#include "core/output_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

using test::errorOf;

TEST(OutputDir, ReplaceableOnlyWhenAbsentEmptyOrMarkedWithTheSameKind) {
  const fs::path dir = test::tempDir("replaceable");
  EXPECT_NO_THROW(requireReplaceable(dir / "absent", "tango-topomap"));
  fs::create_directories(dir / "empty");
  EXPECT_NO_THROW(requireReplaceable(dir / "empty", "tango-topomap"));
  fs::create_directories(dir / "mine");
  writeOutputMarker(dir / "mine", "tango-topomap");
  EXPECT_TRUE(isOutputDir(dir / "mine", "tango-topomap"));
  EXPECT_NO_THROW(requireReplaceable(dir / "mine", "tango-topomap"));

  fs::create_directories(dir / "users");
  test::writeBytes(dir / "users" / "thesis.tex", "years of work");
  EXPECT_NE(errorOf([&] { requireReplaceable(dir / "users", "tango-topomap"); }).find("tango did not write"),
            std::string::npos);
  test::writeBytes(dir / "file", "x");
  EXPECT_NE(errorOf([&] { requireReplaceable(dir / "file", "tango-topomap"); }).find("is not a folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { requireReplaceable(dir / "mine", "tango-dataset"); }).find("'tango-topomap' folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { requireReplaceable(dir / "file" / "sub", "tango-topomap"); }).find("Not a directory"),
            std::string::npos);
}

TEST(OutputDir, ClaimCreatesTheFolderAndItsMarkerOnce) {
  const fs::path dir = test::tempDir("claim") / "eval";
  claimOutputDir(dir, "tango-eval");
  EXPECT_TRUE(isOutputDir(dir, "tango-eval"));
  test::writeBytes(dir / "results.jsonl", "");
  claimOutputDir(dir, "tango-eval");  // resuming: same kind, content kept
  EXPECT_TRUE(fs::exists(dir / "results.jsonl"));
  EXPECT_THROW(claimOutputDir(dir, "tango-dataset"), Error);
}

// Before: an episode id of "../../../x" made eval write outside --out.
TEST(OutputDir, PathInsideRefusesEveryEscape) {
  const fs::path out = "/results";
  EXPECT_EQ(pathInside(out, fs::path("ep_1") / "run.png"), fs::path("/results/ep_1/run.png"));
  for (const char* bad : {"../x", "../../../x", "a/../../x", "/etc/passwd", "", ".", "a/./b", "a//"})
    EXPECT_THROW(pathInside(out, bad), Error) << bad;
  EXPECT_THROW(requirePlainName("a/b", "episode id"), Error);
  EXPECT_THROW(requirePlainName("..", "episode id"), Error);
  EXPECT_THROW(requirePlainName(std::string("a\0b", 3), "episode id"), Error);
  EXPECT_NO_THROW(requirePlainName("house0001_ep00_chair_7", "episode id"));
}

}  // namespace
}  // namespace tango
