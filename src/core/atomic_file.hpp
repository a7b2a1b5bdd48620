#pragma once
// Writes that never leave a half-written file or folder behind: content goes to a
// temporary sibling first and is renamed into place only when complete.
#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>

namespace tango {

// Writes `bytes` to `path` atomically (temp file in the same folder, then rename).
void writeFileAtomic(const std::filesystem::path& path, const std::string& bytes);

// Encodes `image` by the extension of `path` (.png, .jpg, .tiff) and writes it atomically.
// tango::Error if OpenCV cannot encode that type to that format.
void writeImageAtomic(const std::filesystem::path& path, const cv::Mat& image);

// Reads an image with cv::IMREAD_UNCHANGED; tango::Error naming the file if it is
// missing or cannot be decoded.
cv::Mat readImage(const std::filesystem::path& path);

// A folder built under a temporary name and moved into place by commit(). If the
// object is destroyed without commit() (an exception), the temporary folder is removed.
class AtomicDir {
 public:
  explicit AtomicDir(std::filesystem::path final_path);
  ~AtomicDir();
  AtomicDir(const AtomicDir&) = delete;
  AtomicDir& operator=(const AtomicDir&) = delete;

  const std::filesystem::path& path() const { return tmp_; }  // write here
  // Replaces any existing folder at the final path with the temporary one.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

}  // namespace tango
