#include "core/image_type.hpp"

#include <fmt/format.h>

namespace tango {

const char* elementTypeName(int cv_depth) {
  switch (cv_depth) {
    case CV_8U: return "uint8";
    case CV_8S: return "int8";
    case CV_16U: return "uint16";
    case CV_16S: return "int16";
    case CV_32S: return "int32";
    case CV_32F: return "float32";
    case CV_64F: return "float64";
    case CV_16F: return "float16";
    default: return "unknown";
  }
}

std::string describeImage(const cv::Mat& image) {
  if (image.empty()) return "empty";
  if (image.channels() == 1) return fmt::format("{} ({}, {})", elementTypeName(image.depth()), image.rows, image.cols);
  return fmt::format("{} ({}, {}, {})", elementTypeName(image.depth()), image.rows, image.cols, image.channels());
}

}  // namespace tango
