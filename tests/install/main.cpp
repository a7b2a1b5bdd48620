// One TANGO controller step on a synthetic view, through the installed headers and
// libraries: a flat floor below the horizon, the goal on the floor at the right edge.
#include <tango/control/tango_controller.hpp>
#include <tango/core/version.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const tango::CameraConfig camera;  // 320 x 240, 120 degrees, 0.4 m above the floor
  const tango::Intrinsics k = tango::control::controllerIntrinsics(camera, false);
  tango::control::ControlInput input;
  input.depth = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0));
  input.traversable = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(0));
  input.goal_mask = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(99));  // 99: unknown
  for (int r = static_cast<int>(k.cy) + 2; r < k.height; ++r) {
    const float depth = static_cast<float>(camera.height_m * k.fy / (r - k.cy));  // planar floor
    for (int c = 0; c < k.width; ++c) {
      input.depth.at<float>(r, c) = depth;
      input.traversable.at<uchar>(r, c) = 1;
      if (c > k.width * 7 / 8 && r > k.cy + 30) input.goal_mask.at<float>(r, c) = 1.0f;
    }
  }
  tango::control::TangoController controller(tango::control::TangoControllerConfig{}, k);
  const tango::control::ControlOutput out = controller.step(input);
  std::printf("tango %s (%s): %s, v = %.3f m, yaw = %.3f rad\n", std::string(tango::core::version()).c_str(),
              std::string(tango::core::gitCommit()).c_str(), tango::control::toString(out.acting),
              out.command.v_m, out.command.yaw_rad);
  // yaw > 0 turns right, toward the goal.
  return std::isfinite(out.command.yaw_rad) && out.command.yaw_rad > 0 ? 0 : 1;
}
