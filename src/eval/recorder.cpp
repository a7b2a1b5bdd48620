#include "eval/recorder.hpp"

#include <fmt/format.h>

#include <opencv2/videoio.hpp>

#include "core/error.hpp"

namespace tango::eval {

struct EpisodeRecorder::Video {
  cv::VideoWriter writer;
};

EpisodeRecorder::EpisodeRecorder(std::filesystem::path dir, double fps)
    : out_(std::move(dir), kRecordingKind), fps_(fps), video_(std::make_unique<Video>()) {
  require(fps > 0 && fps <= 120, "recorder fps = {}: expected in (0, 120]", fps);
}

EpisodeRecorder::~EpisodeRecorder() = default;

void EpisodeRecorder::add(const cv::Mat& panel) {
  require(panel.type() == CV_8UC3, "recorder: panel must be CV_8UC3 BGR");
  if (frames_ == 0) {
    video_->writer.open((out_.path() / "episode.mp4").string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_,
                        panel.size());
    require(video_->writer.isOpened(), "cannot open an mp4v video writer in '{}'", out_.path().string());
  }
  writeImageAtomic(out_.path() / "frames" / fmt::format("{:04d}.png", frames_), panel);
  video_->writer.write(panel);
  ++frames_;
}

void EpisodeRecorder::finish() {
  video_->writer.release();
  out_.commit();
}

}  // namespace tango::eval
