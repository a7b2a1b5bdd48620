#pragma once
// Per-step panels like the reference's plots: RGB, segments, goal mask, traversable mask
// and the BEV cost map with the planned path, for recordings (eval) and replays
// (`tango navigate --panels`).
#include <opencv2/core/mat.hpp>
#include <string>

#include "control/bev.hpp"
#include "nav/navigator.hpp"

namespace tango::nav {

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

// The panel of a Navigator step: `rgb` is the frame (CV_8UC3 RGB); the segments tile shows
// the step's segments, or `instances` (simulator ids, may be empty) when it has none;
// `bev` is the BEV config the controller drew with; `teach_rgb` (CV_8UC3 RGB, may be empty)
// is the teach image of the step's estimate, shown with it and the LOST flag.
cv::Mat navStepPanel(const NavStep& step, const cv::Mat& rgb, const cv::Mat& instances, const control::BevConfig& bev,
                     const std::string& caption, const cv::Mat& teach_rgb = cv::Mat());

}  // namespace tango::nav
