#pragma once
// MP4 files that browsers and GitHub play: H.264 (fourcc avc1, through OpenCV's FFmpeg
// back-end, which Debian 12's OpenCV can write) where the OpenCV build can encode it,
// else MPEG-4 Part 2 (mp4v, which most players but no browser play) with a warning.
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

namespace tango::eval {

class Mp4Writer {
 public:
  // Opens `path` for frames of `size` (odd sizes are padded to even: H.264 needs them).
  // tango::Error if neither codec opens, or on fps outside (0, 120] or an empty size.
  Mp4Writer(const std::filesystem::path& path, double fps, cv::Size size);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // A CV_8UC3 BGR frame of the size given at opening; tango::Error otherwise.
  void write(const cv::Mat& bgr);
  // Finishes the file (also done by the destructor).
  void close();
  // "h264" or "mp4v": what the file is encoded with.
  const std::string& codec() const { return codec_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string codec_;
  cv::Size size_;
};

// The fourcc of `path`'s video stream as OpenCV reads it back (CAP_PROP_FOURCC), lower
// case, e.g. "avc1" or "h264" for H.264, "mp4v" for MPEG-4 Part 2; "" if it cannot be opened.
std::string videoFourcc(const std::filesystem::path& path);

}  // namespace tango::eval
