#include "sim/observation_panel.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.hpp"

namespace tango::sim {

cv::Mat observationPanel(const Observation& obs, double max_depth_m) {
  validateObservation(obs, "observationPanel");
  std::vector<cv::Mat> parts{obs.rgb};
  if (!obs.depth.empty()) parts.push_back(colorizeDepth(obs.depth, max_depth_m));
  if (!obs.instances.empty()) parts.push_back(colorizeInstances(obs.instances));
  cv::Mat panel;
  cv::hconcat(parts, panel);
  return panel;
}

}  // namespace tango::sim
