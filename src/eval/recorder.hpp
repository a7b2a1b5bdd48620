#pragma once
// Per-step panels like the reference's plots (RGB, segments, goal mask, traversable
// mask, BEV cost map with the planned path), written as PNG frames and an MP4
// (H.264 where OpenCV can write it, video_writer.hpp). Frames go to a temporary folder
// that is moved into place by finish(); an episode that throws leaves nothing half-written.
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/atomic_file.hpp"

namespace tango::eval {

struct StepPanelInputs {
  cv::Mat rgb;          // CV_8UC3 RGB
  cv::Mat instances;    // CV_32SC1 instance ids or segment labels (0 = none); may be empty
  cv::Mat goal_mask;    // CV_32FC1 path-length costs, >= 99 unknown; may be empty
  cv::Mat traversable;  // CV_8UC1 0/1; may be empty
  cv::Mat controller;   // CV_8UC3 BGR controller picture (BEV, path); may be empty
  std::string caption;  // e.g. "step 42  tango  v=0.05 yaw=+3.1°"
  cv::Mat teach_rgb;    // CV_8UC3 RGB teach image the localiser places the robot at; may be empty
  std::string teach_caption;  // e.g. "localised: teach image 12"
  bool lost = false;          // the localiser lost track this step (drawn as a red LOST flag)
};

// One BGR panel: a 3×2 grid of tiles at the RGB size, with captions; the sixth tile shows
// the localised teach image (when given) under the step caption, and LOST when lost.
cv::Mat composeStepPanel(const StepPanelInputs& inputs);

// Colour-maps a goal mask: low cost bright, >= 99 grey. BGR.
cv::Mat colorizeGoalMask(const cv::Mat& goal_mask);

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
