#pragma once
// The perception back-ends that see live frames (segmenter, depth, traversability), made
// once for one camera. A Navigator makes its own, or shares one made for its config's
// camera with other Navigators (eval runs of one episode); a frame from another camera
// makes the Navigator build a new one.
#include <memory>
#include <optional>

#include "core/camera.hpp"
#include "perception/depth_source.hpp"
#include "perception/perception_config.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"

namespace tango::nav {

class NavPerception {
 public:
  // tango::Error if a back-end cannot be made (unknown kind, missing model file, gt
  // traversability without context.categories).
  NavPerception(const perception::PerceptionConfig& config, const perception::PerceptionContext& context);

  const perception::Segmenter& segmenter() const { return *segmenter_; }
  const perception::DepthSource& depth() const { return *depth_; }
  const perception::Traversability& traversability() const { return *traversability_; }
  const perception::PerceptionContext& context() const { return context_; }

 private:
  perception::PerceptionContext context_;
  std::unique_ptr<perception::Segmenter> segmenter_;
  std::unique_ptr<perception::DepthSource> depth_;
  std::unique_ptr<perception::Traversability> traversability_;
};

// The camera of frames with intrinsics `k` on the robot of `base` (mount height, depth
// range): size from k, hfov from fx, square-pixel flag off.
CameraConfig cameraWithIntrinsics(const CameraConfig& base, const Intrinsics& k);

}  // namespace tango::nav
