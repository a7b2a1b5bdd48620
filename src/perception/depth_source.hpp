#pragma once
// Metric depth for a frame: the sensor's (simulator or RGB-D camera) or predicted.
#include <memory>

#include "core/observation.hpp"

namespace tango::perception {

struct PerceptionConfig;
struct PerceptionContext;

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  // CV_32FC1 planar depth in metres, rgb-sized; 0 = unknown.
  virtual cv::Mat depth(const Observation& obs) const = 0;
};

std::unique_ptr<DepthSource> makeDepthSource(const PerceptionConfig& config, const PerceptionContext& context);

}  // namespace tango::perception
