#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/core.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
namespace fs = std::filesystem;

TEST(Npy, RoundTripsEveryDtype) {
  const fs::path dir = test::tempDir("npy");
  for (int type : {CV_8UC1, CV_16UC1, CV_32SC1, CV_32FC1, CV_64FC1, CV_8UC3, CV_16SC1}) {
    cv::Mat a(7, 5, type);
    cv::randu(a, 0, 100);
    writeNpy(dir / "a.npy", a);
    const cv::Mat b = readNpy(dir / "a.npy");
    ASSERT_EQ(b.type(), a.type());
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << type;
  }
}

TEST(Npy, InMemoryBytesAreTheFileBytes) {
  const fs::path dir = test::tempDir("npy_bytes");
  cv::Mat a(3, 6, CV_32FC1);
  cv::randu(a, -1, 1);
  writeNpy(dir / "a.npy", a);
  const std::string bytes = encodeNpy(a);
  EXPECT_EQ(bytes, test::readBytes(dir / "a.npy"));
  EXPECT_EQ(cv::norm(decodeNpy(bytes, "a"), a, cv::NORM_INF), 0.0);
  try {
    decodeNpy(bytes.substr(0, bytes.size() - 4), "places/descriptors.npy");
    ADD_FAILURE() << "accepted a truncated array";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("places/descriptors.npy"), std::string::npos) << e.what();
  }
  EXPECT_THROW(encodeNpy(cv::Mat()), Error);
}

TEST(Npy, RejectsDamage) {
  const fs::path dir = test::tempDir("npy_bad");
  cv::Mat a(4, 4, CV_32FC1, cv::Scalar(1.0f));
  writeNpy(dir / "a.npy", a);
  std::string bytes = test::readBytes(dir / "a.npy");
  test::writeBytes(dir / "trunc.npy", bytes.substr(0, bytes.size() - 5));
  test::writeBytes(dir / "magic.npy", "NOTNUMPY" + bytes.substr(8));
  std::string fortran = bytes;
  fortran.replace(fortran.find("False"), 5, "True ");
  test::writeBytes(dir / "fortran.npy", fortran);
  std::string big = bytes;
  big.replace(big.find("<f4"), 3, ">f4");
  test::writeBytes(dir / "big.npy", big);
  for (const char* name : {"trunc.npy", "magic.npy", "fortran.npy", "big.npy", "missing.npy"})
    EXPECT_THROW(readNpy(dir / name), Error) << name;
}

// An npy header as the crash reports had it: `dict` padded to `header_bytes`.
std::string npyBytes(const std::string& dict, std::size_t data_bytes) {
  std::string header = dict + "\n";
  std::string out = "\x93NUMPY";
  out += std::string("\x01\x00", 2);
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  return out + header + std::string(data_bytes, '\0');
}

// Before: std::regex_search recursed per character and overflowed the stack on long
// runs of spaces or long descr/shape strings (SIGSEGV).
TEST(Npy, LongHeaderRunsAreParsedWithoutRecursion) {
  const fs::path dir = test::tempDir("npy_long");
  test::writeBytes(dir / "spaces.npy", npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3)," +
                                                    std::string(60000, ' ') + "}", 24));
  EXPECT_EQ(readNpy(dir / "spaces.npy").size(), cv::Size(3, 2));
  test::writeBytes(dir / "descr.npy", npyBytes("{'descr': '" + std::string(60000, 'f') +
                                                   "', 'fortran_order': False, 'shape': (2, 3), }", 24));
  EXPECT_THROW(readNpy(dir / "descr.npy"), Error);
  test::writeBytes(dir / "shape.npy", npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                                                   std::string(20000, '1') + ", 3), }", 24));
  EXPECT_THROW(readNpy(dir / "shape.npy"), Error);
}

// Before: (-240, -320) read as (240, 320); a 64-byte header declaring 4 TB was allocated
// before the size check.
TEST(Npy, ShapesAreCheckedBeforeAnythingIsAllocated) {
  const fs::path dir = test::tempDir("npy_shape");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{'descr': '<f4', 'fortran_order': False, 'shape': (-2, -3), }", "negative dimension"},
      {"{'descr': '<f8', 'fortran_order': False, 'shape': (1048575, 1048575, 4), }", "its header says"},
      {"{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), 'x': 1}", "unknown key"},
      {"{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3)", "expected '}'"},
      {"{'descr': '<c8', 'fortran_order': False, 'shape': (2, 3), }", "not supported"},
      {"{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (2, 3), }", "structured"},
      {"{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }", "out of range"},
  };
  for (const auto& [dict, needle] : cases) {
    test::writeBytes(dir / "x.npy", npyBytes(dict, 24));
    try {
      readNpy(dir / "x.npy");
      ADD_FAILURE() << dict;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  test::writeBytes(dir / "extra.npy", npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", 25));
  EXPECT_THROW(readNpy(dir / "extra.npy"), Error);  // a byte more than the shape holds
}

TEST(AtomicDir, RemovesTemporaryFolderWithoutCommit) {
  const fs::path dir = test::tempDir("atomic");
  {
    AtomicDir out(dir / "result", "tango-test");
    writeFileAtomic(out.path() / "x.txt", "partial");
  }
  EXPECT_FALSE(fs::exists(dir / "result"));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicDir, CommitReplacesAFolderOfItsOwnKind) {
  const fs::path dir = test::tempDir("atomic2");
  {
    AtomicDir first(dir / "result", "tango-test");
    writeFileAtomic(first.path() / "old.txt", "old");
    first.commit();
  }
  AtomicDir out(dir / "result", "tango-test");
  writeFileAtomic(out.path() / "new.txt", "new");
  out.commit();
  EXPECT_TRUE(fs::exists(dir / "result" / "new.txt"));
  EXPECT_FALSE(fs::exists(dir / "result" / "old.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// Before: commit() replaced whatever was at the final path (`map build --out ~/thesis`
// deleted the folder's contents).
TEST(AtomicDir, RefusesToReplaceWhatTangoDidNotWrite) {
  const fs::path dir = test::tempDir("atomic3");
  fs::create_directories(dir / "thesis");
  test::writeBytes(dir / "thesis" / "chapter1.tex", "years of work");
  EXPECT_THROW(AtomicDir(dir / "thesis", "tango-topomap"), Error);
  test::writeBytes(dir / "notes.txt", "mine");
  EXPECT_THROW(AtomicDir(dir / "notes.txt", "tango-topomap"), Error);
  {
    AtomicDir other(dir / "dataset", "tango-dataset");
    other.commit();
  }
  EXPECT_THROW(AtomicDir(dir / "dataset", "tango-topomap"), Error);  // another kind of tango folder
  // A folder that appears while the work runs is checked again at commit.
  AtomicDir late(dir / "late", "tango-topomap");
  fs::create_directories(dir / "late");
  test::writeBytes(dir / "late" / "x", "mine");
  EXPECT_THROW(late.commit(), Error);
  EXPECT_EQ(test::readBytes(dir / "thesis" / "chapter1.tex"), "years of work");
  EXPECT_EQ(test::readBytes(dir / "notes.txt"), "mine");
  EXPECT_EQ(test::readBytes(dir / "late" / "x"), "mine");
}

// Before: kill -9 during `dataset make` left .<out>.tmp-<pid>-* folders nobody removed.
TEST(AtomicDir, RemovesTemporariesOfDeadProcessesOnly) {
  const fs::path dir = test::tempDir("stale");
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);  // reaped: no such process any more
  const fs::path stale_dir = dir / fmt::format(".ds.tmp-{}-0", dead);
  const fs::path stale_file = dir / fmt::format(".summary.md.tmp-{}-3", dead);
  const fs::path live = dir / fmt::format(".ds.tmp-{}-1", ::getppid());  // a live process: kept
  const fs::path lookalike = dir / ".ds.tmp-notapid-0";
  for (const auto& p : {stale_dir, live, lookalike}) fs::create_directories(p / "episode");
  test::writeBytes(stale_file, "partial");
  AtomicDir out(dir / "ds", "tango-dataset");
  EXPECT_FALSE(fs::exists(stale_dir));
  EXPECT_FALSE(fs::exists(stale_file));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(lookalike));
}

TEST(Image, ReadRejectsCorruptFile) {
  const fs::path dir = test::tempDir("img");
  test::writeBytes(dir / "bad.png", "\x89PNG garbage");
  EXPECT_THROW(readImage(dir / "bad.png"), Error);
  EXPECT_THROW(readImage(dir / "none.png"), Error);
  cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(1234));
  writeImageAtomic(dir / "d.png", depth);
  EXPECT_EQ(cv::norm(readImage(dir / "d.png"), depth, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace tango
