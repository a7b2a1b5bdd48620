#pragma once
// Depth as robots and RGB-D drivers give it, turned into what tango computes with:
// CV_32FC1 planar metres, 0 = no reading. Accepted encodings: float32 or float64 metres,
// uint16 millimetres (ROS's 16UC1). NaN, +inf, -inf and 0 all mean "no reading" and are
// never an error; a negative finite depth is.
#include <opencv2/core/mat.hpp>

#include <filesystem>

namespace tango {

// Float32 depth without NaN, inf or negative values is returned as it is (no copy); an
// empty depth stays empty. tango::Error naming the value and its pixel on a negative
// depth, and naming the type ("uint8 (240, 320, 3)") of any other encoding. `what` names
// the caller.
cv::Mat depthMetres(const cv::Mat& depth, const char* what = "depth");

// A depth file: .npy (float32 / float64 metres or uint16 millimetres), 16-bit PNG
// (millimetres) or TIFF (float metres or uint16 millimetres), through depthMetres.
// tango::Error naming the file if it is missing, undecodable or of another encoding.
cv::Mat readDepthFile(const std::filesystem::path& path);

}  // namespace tango
