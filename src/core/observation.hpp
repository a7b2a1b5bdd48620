#pragma once
// One camera frame as the simulator or a robot delivers it.
#include <opencv2/core/mat.hpp>

namespace tango {

struct Observation {
  cv::Mat rgb;        // CV_8UC3, RGB channel order (not OpenCV's BGR), H×W
  cv::Mat depth;      // CV_32FC1 planar depth in metres, 0 = no hit; empty if not sensed
  cv::Mat instances;  // CV_32SC1 simulator instance ids (>= 0, 0 = none); empty off the simulator
};

// tango::Error unless rgb is CV_8UC3 and depth/instances, when present, are CV_32FC1 /
// CV_32SC1 of the same size; `what` names the caller in the message.
void validateObservation(const Observation& obs, const char* what);

}  // namespace tango
