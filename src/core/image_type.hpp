#pragma once
// Image types in words, for messages: "uint16 (480, 640)" or "uint8 (240, 320, 3)" —
// the element type by name and the shape as numpy writes it (rows, cols[, channels]),
// never an OpenCV type code.
#include <opencv2/core/mat.hpp>
#include <string>

namespace tango {

// "uint8", "int8", "uint16", "int16", "int32", "float32", "float64" (or "float16").
const char* elementTypeName(int cv_depth);
// "<element type> (rows, cols)" or "<element type> (rows, cols, channels)"; "empty" if empty.
std::string describeImage(const cv::Mat& image);

}  // namespace tango
