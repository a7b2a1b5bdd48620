#pragma once
// One camera frame as a robot (or a simulator) hands it to the Navigator, and its
// conversion to the Observation the perception back-ends read.
//
// Depth may be float32 or float64 metres or uint16 millimetres (the encodings of ROS
// depth images and most RGB-D drivers), planar (along the optical axis) and registered
// to the colour image. NaN, +inf, -inf and 0 all mean "no reading": they are never an
// error. A negative finite depth is (core/depth_image.hpp).
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/camera.hpp"
#include "core/enum_names.hpp"
#include "core/geometry.hpp"
#include "core/observation.hpp"

namespace tango::nav {

enum class ColorOrder { kRgb, kBgr };  // channel order of NavFrame::image (OpenCV's is BGR)
const EnumNames<ColorOrder>& enumNames(ColorOrder);

struct NavFrame {
  cv::Mat image;                     // 8-bit, 3 channels (or 4, alpha ignored, or 1, grey), any size
  ColorOrder color = ColorOrder::kRgb;
  cv::Mat depth;                     // optional, see above; image-sized
  std::optional<double> timestamp_s;  // capture time on a monotonic clock, seconds; none: the step time is
                                      // NavigatorConfig::tango.time_delta_s
  std::optional<Intrinsics> intrinsics;  // of `image`; none: the NavigatorConfig camera's
  // Simulator knowledge, for the ground-truth back-ends and goal sources only.
  cv::Mat instances;                 // CV_32SC1 instance ids (0 = none), image-sized
  std::optional<Pose> pose;          // agent pose in the world (gt-metric)
};

// The frame as an Observation: RGB order (converted only when needed), depth in metres,
// instance ids. tango::Error on an empty or non-8-bit image, depth or instances of
// another size than the image, or intrinsics of another size or not a camera.
Observation frameObservation(const NavFrame& frame);

// tango::Error unless `k` describes a `width` × `height` camera (finite, fx, fy > 0).
void validateIntrinsics(const Intrinsics& k, int width, int height, const char* what);

}  // namespace tango::nav
