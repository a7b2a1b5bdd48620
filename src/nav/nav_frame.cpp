#include "nav/nav_frame.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/depth_image.hpp"
#include "core/error.hpp"
#include "core/image_type.hpp"

namespace tango::nav {

const EnumNames<ColorOrder>& enumNames(ColorOrder) {
  static const EnumNames<ColorOrder> k("color order", {{ColorOrder::kRgb, "rgb"}, {ColorOrder::kBgr, "bgr"}});
  return k;
}

void validateIntrinsics(const Intrinsics& k, int width, int height, const char* what) {
  require(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0 && k.fy > 0 && std::isfinite(k.cx) &&
              std::isfinite(k.cy),
          "{}: intrinsics fx={} fy={} cx={} cy={}: expected finite with fx, fy > 0", what, k.fx, k.fy, k.cx, k.cy);
  require(k.width == width && k.height == height, "{}: intrinsics are for {}x{} images, the image is {}x{}", what,
          k.width, k.height, width, height);
}

Observation frameObservation(const NavFrame& frame) {
  const cv::Mat& image = frame.image;
  require(!image.empty(), "navigator frame: no image");
  require(image.depth() == CV_8U && (image.channels() == 3 || image.channels() == 4 || image.channels() == 1),
          "navigator frame: image is {}: expected uint8 with 3 channels (or 4, or 1)", describeImage(image));
  Observation obs;
  const bool rgb = frame.color == ColorOrder::kRgb;
  switch (image.channels()) {
    case 3:
      if (rgb) obs.rgb = image;
      else cv::cvtColor(image, obs.rgb, cv::COLOR_BGR2RGB);
      break;
    case 4: cv::cvtColor(image, obs.rgb, rgb ? cv::COLOR_RGBA2RGB : cv::COLOR_BGRA2RGB); break;
    default: cv::cvtColor(image, obs.rgb, cv::COLOR_GRAY2RGB); break;
  }
  const auto sameSize = [&](const cv::Mat& m, const char* name) {
    require(m.empty() || (m.rows == image.rows && m.cols == image.cols),
            "navigator frame: {} is {}, the image {}: expected the same (rows, cols)", name, describeImage(m),
            describeImage(image));
  };
  sameSize(frame.depth, "depth");
  sameSize(frame.instances, "instances");
  obs.depth = depthMetres(frame.depth, "navigator frame");
  if (!frame.instances.empty()) {
    require(frame.instances.type() == CV_32SC1, "navigator frame: instances are {}: expected int32 (rows, cols)",
            describeImage(frame.instances));
    obs.instances = frame.instances;
  }
  if (frame.intrinsics) validateIntrinsics(*frame.intrinsics, image.cols, image.rows, "navigator frame");
  return obs;
}

}  // namespace tango::nav
