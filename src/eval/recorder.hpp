#pragma once
// Per-step panels (nav/step_panel.hpp) written as PNG frames and an MP4
// (H.264 where OpenCV can write it, video_writer.hpp). Frames go to a temporary folder that is moved into place
// by finish(); an episode that throws leaves nothing half-written.
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/atomic_file.hpp"
#include "nav/step_panel.hpp"

namespace tango::eval {

// The panels themselves are nav's (nav/step_panel.hpp).
using nav::colorizeGoalMask;
using nav::composeStepPanel;
using nav::StepPanelInputs;

inline constexpr const char* kRecordingKind = "tango-recording";  // marker of a recording folder

class EpisodeRecorder {
 public:
  // Frames go to <dir>/frames/NNNN.png and <dir>/episode.mp4 at `fps`.
  EpisodeRecorder(std::filesystem::path dir, double fps = 6.0);
  ~EpisodeRecorder();
  void add(const cv::Mat& panel_bgr);
  // Closes the video and moves the folder into place.
  void finish();

 private:
  AtomicDir out_;
  double fps_;
  int frames_ = 0;
  struct Video;
  std::unique_ptr<Video> video_;
};

}  // namespace tango::eval
