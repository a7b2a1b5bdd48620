#include "eval/video_writer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.hpp"

namespace tango::eval {

struct Mp4Writer::Impl {
  cv::VideoWriter writer;
  cv::Size padded;
};

Mp4Writer::Mp4Writer(const std::filesystem::path& path, double fps, cv::Size size)
    : impl_(std::make_unique<Impl>()), size_(size) {
  require(fps > 0 && fps <= 120, "video fps = {}: expected in (0, 120]", fps);
  require(size.width > 0 && size.height > 0, "video frame size {}x{}: expected > 0", size.width, size.height);
  require(path.parent_path().empty() || std::filesystem::is_directory(path.parent_path()),
          "video '{}': its folder does not exist", path.string());
  impl_->padded = {size.width + size.width % 2, size.height + size.height % 2};
  // FFmpeg prints its own line when an encoder is missing; the warning below says what it means.
  if (impl_->writer.open(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps,
                         impl_->padded)) {
    codec_ = "h264";
    return;
  }
  spdlog::warn("this OpenCV build cannot write H.264: '{}' is MPEG-4 Part 2 (mp4v), which browsers do not play",
               path.string());
  impl_->writer.open(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, impl_->padded);
  require(impl_->writer.isOpened(), "cannot open a video writer (neither H.264 nor mp4v) for '{}'", path.string());
  codec_ = "mp4v";
}

Mp4Writer::~Mp4Writer() { close(); }

void Mp4Writer::write(const cv::Mat& bgr) {
  require(bgr.type() == CV_8UC3 && bgr.size() == size_, "video frame: {}x{} type {}: expected {}x{} CV_8UC3 BGR",
          bgr.cols, bgr.rows, bgr.type(), size_.width, size_.height);
  require(impl_->writer.isOpened(), "video frame written after close()");
  if (impl_->padded == size_) {
    impl_->writer.write(bgr);
    return;
  }
  cv::Mat padded;
  cv::copyMakeBorder(bgr, padded, 0, impl_->padded.height - size_.height, 0, impl_->padded.width - size_.width,
                     cv::BORDER_REPLICATE);
  impl_->writer.write(padded);
}

void Mp4Writer::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

std::string videoFourcc(const std::filesystem::path& path) {
  cv::VideoCapture cap(path.string(), cv::CAP_FFMPEG);
  if (!cap.isOpened()) return "";
  const auto code = static_cast<unsigned>(cap.get(cv::CAP_PROP_FOURCC));
  std::string s;
  for (int i = 0; i < 4; ++i) s += static_cast<char>(std::tolower(static_cast<int>((code >> (8 * i)) & 0xFF)));
  return s;
}

}  // namespace tango::eval
