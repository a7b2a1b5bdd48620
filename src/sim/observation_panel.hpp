#pragma once
// Pictures of observations for people: depth and instance images in colour, and the
// three side by side. All outputs are CV_8UC3 in RGB order (convert to BGR only to
// write with OpenCV).
#include <opencv2/core/mat.hpp>

#include "core/observation.hpp"

namespace tango::sim {

// Depth (CV_32FC1, metres) through a turbo colour map over [0, max_depth_m]; 0 (no hit)
// is black. tango::Error on a wrong type or max_depth_m <= 0.
cv::Mat colorizeDepth(const cv::Mat& depth, double max_depth_m);

// Instance ids (CV_32SC1) as colours from a hash of the id (the same id always gets the
// same colour); 0 is black. tango::Error on a wrong type.
cv::Mat colorizeInstances(const cv::Mat& instances);

// rgb | depth | instances, side by side (missing depth / instances are left out).
// tango::Error on an invalid observation (validateObservation).
cv::Mat observationPanel(const Observation& obs, double max_depth_m);

}  // namespace tango::sim
