#pragma once
// Pictures of observations for people: depth and instance images in colour, and the
// three side by side. All outputs are CV_8UC3 in RGB order (convert to BGR only to
// write with OpenCV).
#include <opencv2/core/mat.hpp>

#include "core/colorize.hpp"
#include "core/observation.hpp"

namespace tango::sim {

using tango::colorizeDepth;      // core/colorize.hpp
using tango::colorizeInstances;  // core/colorize.hpp

// rgb | depth | instances, side by side (missing depth / instances are left out).
// tango::Error on an invalid observation (validateObservation).
cv::Mat observationPanel(const Observation& obs, double max_depth_m);

}  // namespace tango::sim
