#pragma once
// RoboHop segment servoing (paper Eq. 1, docs/reference.md §12): steer toward the softmax-weighted
// mean horizontal offset of the segments with known path-length costs.
#include <vector>

#include "control/control_types.hpp"
#include "control/controller_config.hpp"

namespace tango::control {

// One segment per instance id (0 included), ascending ids: centroid = mean pixel, cost =
// goal mask at the instance's first pixel in row-major order (docs/reference.md §12.1).
// instances: CV_32SC1, goal_mask: CV_32FC1 of the same size; tango::Error otherwise.
std::vector<SegmentCost> segmentsFromInstances(const cv::Mat& instances, const cv::Mat& goal_mask);

// One segment per 4-connected region of equal goal-mask value, in row-major order of
// their first pixels; cost = that value. tango::Error on a wrong type or non-finite value.
std::vector<SegmentCost> segmentsFromGoalMask(const cv::Mat& goal_mask);

// Eq. 1: inliers = cost < outlier_cost; <= 1 inlier → {degenerate_v_m, degenerate_yaw_rad}.
// Otherwise l_i = min-max normalised cost, w_i = softmax(tau * (1 - l_i)) (all costs equal:
// w_i = 1/n, or 1 with reference_compat, the reference's unnormalised sum),
// x_off = sum w_i (x_i - centre), yaw = gain * x_off / (W/2) (> 0 = turn right), v = v_m.
// centre = (W-1)/2, the optical axis of square-pixel intrinsics, or W//2 with
// reference_compat. Fills `debug`. tango::Error on a non-finite cost or centroid, a
// centroid outside the image (x not in [0, W-1] or y < 0) or W < 2.
Command roboHopCommand(const std::vector<SegmentCost>& segments, int image_width, const RoboHopConfig& config,
                       bool reference_compat, RoboHopDebug& debug);

// The segments RoboHop uses for `input` (ControlInput::segments, else instances, else
// the goal mask's regions).
std::vector<SegmentCost> roboHopSegments(const ControlInput& input);

// The RoboHop method as a per-episode controller. Unlike the reference's robohop method it
// does not feed its output velocity back in (docs/reference.md §12.7): v never latches at 0.
class RoboHopController {
 public:
  explicit RoboHopController(RoboHopConfig config = {}, bool reference_compat = false);
  // tango::Error on a missing or malformed goal mask / segment input.
  ControlOutput step(const ControlInput& input) const;

 private:
  RoboHopConfig config_;
  bool reference_compat_;
};

}  // namespace tango::control
