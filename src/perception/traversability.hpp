#pragma once
// Per-pixel traversable-ground mask for the TANGO controller's BEV.
#include <memory>

#include "core/observation.hpp"
#include "perception/segments.hpp"

namespace tango::perception {

struct PerceptionConfig;
struct PerceptionContext;

class Traversability {
 public:
  virtual ~Traversability() = default;
  // CV_8UC1, rgb-sized, 1 = traversable, 0 = not. `depth` is the metric depth in use
  // this step (sensor or predicted); `segments` the frame's segments (may be empty).
  virtual cv::Mat traversable(const Observation& obs, const Segments& segments, const cv::Mat& depth) const = 0;
};

std::unique_ptr<Traversability> makeTraversability(const PerceptionConfig& config, const PerceptionContext& context);

}  // namespace tango::perception
