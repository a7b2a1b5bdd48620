#include "core/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace tango {
namespace {

// Unique per process and call, so concurrent writers never share a temp name.
fs::path tempSibling(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() /
         fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter.fetch_add(1));
}

}  // namespace

void writeFileAtomic(const fs::path& path, const std::string& bytes) {
  if (!path.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    require(!ec, "cannot create folder '{}': {}", path.parent_path().string(), ec.message());
  }
  const fs::path tmp = tempSibling(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    require(out.good(), "cannot write '{}'", tmp.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out.good()) {
      out.close();
      fs::remove(tmp);
      fail("write to '{}' failed (disk full?)", path.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    fail("cannot move '{}' into place: {}", path.string(), ec.message());
  }
}

void writeImageAtomic(const fs::path& path, const cv::Mat& image) {
  require(!image.empty(), "cannot write empty image to '{}'", path.string());
  std::vector<uchar> buffer;
  bool ok = false;
  try {
    ok = cv::imencode(path.extension().string(), image, buffer);
  } catch (const cv::Exception& e) {
    fail("cannot encode image for '{}': {}", path.string(), e.what());
  }
  require(ok, "cannot encode image for '{}' (type {}, {} channels)", path.string(), image.depth(), image.channels());
  writeFileAtomic(path, std::string(buffer.begin(), buffer.end()));
}

cv::Mat readImage(const fs::path& path) {
  require(fs::is_regular_file(path), "image '{}' does not exist", path.string());
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    fail("cannot decode image '{}': {}", path.string(), e.what());
  }
  require(!image.empty(), "cannot decode image '{}': corrupt or unsupported format", path.string());
  return image;
}

AtomicDir::AtomicDir(fs::path final_path) : final_(std::move(final_path)) {
  require(!final_.filename().empty(), "output folder path '{}' has no name", final_.string());
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path());
  tmp_ = tempSibling(final_);
  std::error_code ec;
  fs::create_directories(tmp_, ec);
  require(!ec, "cannot create folder '{}': {}", tmp_.string(), ec.message());
}

AtomicDir::~AtomicDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicDir::commit() {
  std::error_code ec;
  if (fs::exists(final_)) {
    // Move the old folder aside first so a failure never leaves neither.
    const fs::path old = tempSibling(final_);
    fs::rename(final_, old, ec);
    require(!ec, "cannot replace '{}': {}", final_.string(), ec.message());
    fs::rename(tmp_, final_, ec);
    if (ec) {
      fs::rename(old, final_);
      fail("cannot move '{}' into place: {}", final_.string(), ec.message());
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp_, final_, ec);
    require(!ec, "cannot move '{}' into place: {}", final_.string(), ec.message());
  }
  committed_ = true;
}

}  // namespace tango
