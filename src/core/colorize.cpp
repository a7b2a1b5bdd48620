#include "core/colorize.hpp"

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tango {

cv::Mat colorizeDepth(const cv::Mat& depth, double max_depth_m) {
  require(depth.type() == CV_32FC1, "colorizeDepth: depth type {}: expected CV_32FC1", depth.type());
  require(std::isfinite(max_depth_m) && max_depth_m > 0, "colorizeDepth: max_depth_m = {}: expected > 0", max_depth_m);
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8UC1, 255.0 / max_depth_m);
  cv::Mat bgr;
  cv::applyColorMap(scaled, bgr, cv::COLORMAP_TURBO);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  rgb.setTo(cv::Scalar::all(0), depth <= 0.0f);
  return rgb;
}

cv::Mat colorizeInstances(const cv::Mat& instances) {
  require(instances.type() == CV_32SC1, "colorizeInstances: type {}: expected CV_32SC1", instances.type());
  cv::Mat rgb(instances.size(), CV_8UC3);
  for (int r = 0; r < instances.rows; ++r) {
    const auto* id = instances.ptr<std::int32_t>(r);
    auto* px = rgb.ptr<cv::Vec3b>(r);
    for (int c = 0; c < instances.cols; ++c) {
      if (id[c] == 0) {
        px[c] = cv::Vec3b(0, 0, 0);
        continue;
      }
      std::uint32_t h = static_cast<std::uint32_t>(id[c]) * 0x9E3779B1U;
      h ^= h >> 15;
      h *= 0x85EBCA77U;
      h ^= h >> 13;
      // Keep colours away from black so "none" stays distinguishable.
      px[c] = cv::Vec3b(static_cast<std::uint8_t>(60 + (h & 0xff) % 196), static_cast<std::uint8_t>(60 + ((h >> 8) & 0xff) % 196),
                        static_cast<std::uint8_t>(60 + ((h >> 16) & 0xff) % 196));
    }
  }
  return rgb;
}

}  // namespace tango
