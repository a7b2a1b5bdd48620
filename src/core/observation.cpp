#include "core/observation.hpp"

#include "core/error.hpp"

namespace tango {

void validateObservation(const Observation& obs, const char* what) {
  require(!obs.rgb.empty(), "{}: observation has no RGB image", what);
  require(obs.rgb.type() == CV_8UC3, "{}: rgb has OpenCV type {}: expected CV_8UC3", what, obs.rgb.type());
  if (!obs.depth.empty()) {
    require(obs.depth.type() == CV_32FC1, "{}: depth has OpenCV type {}: expected CV_32FC1 metres", what,
            obs.depth.type());
    require(obs.depth.size() == obs.rgb.size(), "{}: depth is {}x{}, rgb {}x{}: expected the same size", what,
            obs.depth.cols, obs.depth.rows, obs.rgb.cols, obs.rgb.rows);
  }
  if (!obs.instances.empty()) {
    require(obs.instances.type() == CV_32SC1, "{}: instances have OpenCV type {}: expected CV_32SC1", what,
            obs.instances.type());
    require(obs.instances.size() == obs.rgb.size(), "{}: instances are {}x{}, rgb {}x{}: expected the same size",
            what, obs.instances.cols, obs.instances.rows, obs.rgb.cols, obs.rgb.rows);
  }
}

}  // namespace tango
