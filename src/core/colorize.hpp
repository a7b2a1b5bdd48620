#pragma once
// Depth and instance (or segment label) images in colour, for people. Outputs are
// CV_8UC3 in RGB order (convert to BGR only to write with OpenCV).
#include <opencv2/core/mat.hpp>

namespace tango {

// Depth (CV_32FC1, metres) through a turbo colour map over [0, max_depth_m]; 0 (no hit)
// is black. tango::Error on a wrong type or max_depth_m <= 0.
cv::Mat colorizeDepth(const cv::Mat& depth, double max_depth_m);

// Instance ids or segment labels (CV_32SC1) as colours from a hash of the id (the same id
// always gets the same colour); 0 is black. tango::Error on a wrong type.
cv::Mat colorizeInstances(const cv::Mat& instances);

}  // namespace tango
