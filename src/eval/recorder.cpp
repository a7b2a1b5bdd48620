#include "eval/recorder.hpp"

#include <fmt/format.h>

#include <optional>

#include "core/error.hpp"
#include "eval/video_writer.hpp"

namespace tango::eval {

struct EpisodeRecorder::Video {
  std::optional<Mp4Writer> writer;  // opened at the first panel (its size)
};

EpisodeRecorder::EpisodeRecorder(std::filesystem::path dir, double fps)
    : out_(std::move(dir), kRecordingKind), fps_(fps), video_(std::make_unique<Video>()) {
  require(fps > 0 && fps <= 120, "recorder fps = {}: expected in (0, 120]", fps);
}

EpisodeRecorder::~EpisodeRecorder() = default;

void EpisodeRecorder::add(const cv::Mat& panel) {
  require(panel.type() == CV_8UC3, "recorder: panel must be CV_8UC3 BGR");
  if (frames_ == 0) video_->writer.emplace(out_.path() / "episode.mp4", fps_, panel.size());
  writeImageAtomic(out_.path() / "frames" / fmt::format("{:04d}.png", frames_), panel);
  video_->writer->write(panel);
  ++frames_;
}

void EpisodeRecorder::finish() {
  if (video_->writer) video_->writer->close();
  out_.commit();
}

}  // namespace tango::eval
