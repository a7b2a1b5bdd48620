#include "nav/step_panel.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "control/controller_vis.hpp"
#include "core/colorize.hpp"
#include "core/error.hpp"

namespace tango::nav {

namespace {

cv::Mat tile(const cv::Mat& bgr, cv::Size size, const std::string& title) {
  cv::Mat out(size, CV_8UC3, cv::Scalar(40, 40, 40));
  if (!bgr.empty()) {
    cv::Mat resized;
    cv::resize(bgr, resized, size, 0, 0, cv::INTER_NEAREST);
    resized.copyTo(out);
  }
  cv::putText(out, title, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(out, title, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {255, 255, 255}, 1, cv::LINE_AA);
  return out;
}

// The teach image as BGR, or nothing.
cv::Mat localisedTeach(const StepPanelInputs& in) {
  if (in.teach_rgb.empty()) return {};
  require(in.teach_rgb.type() == CV_8UC3, "step panel: teach image must be CV_8UC3 RGB");
  cv::Mat bgr;
  cv::cvtColor(in.teach_rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

cv::Mat colorizeGoalMask(const cv::Mat& goal_mask) {
  require(goal_mask.type() == CV_32FC1, "colorizeGoalMask: type {}: expected CV_32FC1", goal_mask.type());
  double max_known = 0.0;
  for (int r = 0; r < goal_mask.rows; ++r)
    for (int c = 0; c < goal_mask.cols; ++c) {
      const float v = goal_mask.at<float>(r, c);
      if (v < 99.f) max_known = std::max(max_known, static_cast<double>(v));
    }
  cv::Mat scaled(goal_mask.size(), CV_8UC1);
  for (int r = 0; r < goal_mask.rows; ++r)
    for (int c = 0; c < goal_mask.cols; ++c) {
      const float v = goal_mask.at<float>(r, c);
      scaled.at<uchar>(r, c) = v >= 99.f ? 0 : static_cast<uchar>(255.0 - 215.0 * (max_known > 0 ? v / max_known : 0));
    }
  cv::Mat out;
  cv::applyColorMap(scaled, out, cv::COLORMAP_INFERNO);
  for (int r = 0; r < goal_mask.rows; ++r)
    for (int c = 0; c < goal_mask.cols; ++c)
      if (goal_mask.at<float>(r, c) >= 99.f) out.at<cv::Vec3b>(r, c) = {90, 90, 90};
  return out;
}

cv::Mat composeStepPanel(const StepPanelInputs& in) {
  require(!in.rgb.empty() && in.rgb.type() == CV_8UC3, "step panel: rgb must be CV_8UC3");
  const cv::Size size = in.rgb.size();
  cv::Mat rgb_bgr;
  cv::cvtColor(in.rgb, rgb_bgr, cv::COLOR_RGB2BGR);
  cv::Mat trav;
  if (!in.traversable.empty()) {
    trav = rgb_bgr.clone();
    for (int r = 0; r < trav.rows; ++r)
      for (int c = 0; c < trav.cols; ++c)
        if (in.traversable.at<uchar>(r, c)) trav.at<cv::Vec3b>(r, c) = trav.at<cv::Vec3b>(r, c) / 2 + cv::Vec3b(0, 127, 0);
  }
  const cv::Mat tiles[6] = {tile(rgb_bgr, size, "rgb"),
                            tile(in.instances.empty() ? cv::Mat() : colorizeInstances(in.instances), size, "segments"),
                            tile(in.goal_mask.empty() ? cv::Mat() : colorizeGoalMask(in.goal_mask), size, "goal mask"),
                            tile(trav, size, "traversable"),
                            // The controller picture carries its own caption (acting controller, command).
                            tile(in.controller, size, in.controller.empty() ? "controller" : ""),
                            tile(localisedTeach(in), size, in.teach_caption)};
  cv::Mat top, bottom, panel;
  cv::hconcat(std::vector<cv::Mat>{tiles[0], tiles[1], tiles[2]}, top);
  cv::hconcat(std::vector<cv::Mat>{tiles[3], tiles[4], tiles[5]}, bottom);
  cv::vconcat(top, bottom, panel);
  // The sixth tile also holds the step caption (on a dark strip at its foot) and the lost flag.
  const cv::Rect strip(2 * size.width, 2 * size.height - 22, size.width, 22);
  panel(strip).setTo(cv::Scalar(40, 40, 40));
  cv::putText(panel, in.caption, {strip.x + 6, strip.y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255}, 1,
              cv::LINE_AA);
  if (in.lost) {
    const cv::Point at{3 * size.width - 58, size.height + 44};  // below the teach caption
    cv::rectangle(panel, {at.x - 6, at.y - 18}, {at.x + 50, at.y + 6}, {0, 0, 200}, cv::FILLED);
    cv::putText(panel, "LOST", at, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1, cv::LINE_AA);
  }
  return panel;
}

cv::Mat navStepPanel(const NavStep& step, const cv::Mat& rgb, const cv::Mat& instances, const control::BevConfig& bev,
                     const std::string& caption, const cv::Mat& teach_rgb) {
  StepPanelInputs panel{rgb, cv::Mat(), step.goal.costs, step.traversable, cv::Mat(), caption, cv::Mat(), {}};
  if (step.image) {
    panel.teach_rgb = teach_rgb;
    panel.teach_caption = fmt::format("localised: teach image {}", *step.image);
  }
  panel.lost = step.localization == LocalizationStatus::kLost;
  panel.instances = step.segments.empty() ? instances : cv::Mat(step.segments.labelImage() + 1);
  if (step.control.tango.bev.free.data)
    cv::cvtColor(control::renderControlDebug(step.control, bev, 3), panel.controller, cv::COLOR_RGB2BGR);
  return composeStepPanel(panel);
}

}  // namespace tango::nav
