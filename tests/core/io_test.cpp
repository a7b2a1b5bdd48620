#include <gtest/gtest.h>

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

TEST(AtomicDir, RemovesTemporaryFolderWithoutCommit) {
  const fs::path dir = test::tempDir("atomic");
  {
    AtomicDir out(dir / "result");
    writeFileAtomic(out.path() / "x.txt", "partial");
  }
  EXPECT_FALSE(fs::exists(dir / "result"));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicDir, CommitReplacesExistingFolder) {
  const fs::path dir = test::tempDir("atomic2");
  fs::create_directories(dir / "result");
  writeFileAtomic(dir / "result" / "old.txt", "old");
  AtomicDir out(dir / "result");
  writeFileAtomic(out.path() / "new.txt", "new");
  out.commit();
  EXPECT_TRUE(fs::exists(dir / "result" / "new.txt"));
  EXPECT_FALSE(fs::exists(dir / "result" / "old.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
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
