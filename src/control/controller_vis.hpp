#pragma once
// A picture of one controller step, for debugging and eval's per-step panels.
#include <opencv2/core/mat.hpp>

#include "control/bev.hpp"
#include "control/control_types.hpp"

namespace tango::control {

// CV_8UC3 in RGB order, forward up, the robot at the bottom centre; two panels of
// rows x cols cells, `cell_px` pixels each, under a one-line header (acting controller,
// reason, command):
//  left:  occupancy — unobserved black, free removed by the margin dark green, free light
//         green, occupied red;
//  right: cost map (white = 0, black = cost_scale) with the planned cells blue, the
//         smoothed path yellow, the start cyan and the goal cell magenta.
// tango::Error if the debug record holds no BEV (a RoboHop-only step) or cell_px < 1.
cv::Mat renderControlDebug(const ControlOutput& out, const BevConfig& bev, int cell_px = 4);

}  // namespace tango::control
