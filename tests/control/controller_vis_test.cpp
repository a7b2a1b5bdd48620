#include "control/controller_vis.hpp"

#include <gtest/gtest.h>

#include "control/tango_controller.hpp"
#include "control/test_scene.hpp"
#include "core/error.hpp"

namespace tango::control {
namespace {

TEST(RenderControlDebug, DrawsBothPanelsWithPathAndGoal) {
  test::Scene s;
  s.boxes = {{-0.8, 0.1, 1.0, 1.3, 0.6}, {0.0, 0.12, 3.0, 3.2, 2.0, 0.0f}};
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  TangoController c(TangoControllerConfig{}, k);
  const ControlOutput out = c.step(test::render(s, k).input());
  ASSERT_TRUE(out.tango.goal.goal_known);
  const cv::Mat img = renderControlDebug(out, BevConfig{}, 4);
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, 2 * 80 * 4 + 4);
  EXPECT_EQ(img.rows, 18 + 80 * 4);
  // The goal cell (magenta) in the right panel, forward up.
  const BevCell g = out.tango.goal.cell;
  const cv::Vec3b goal = img.at<cv::Vec3b>(18 + (79 - g.row) * 4 + 1, 80 * 4 + 4 + g.col * 4 + 1);
  EXPECT_EQ(goal, cv::Vec3b(230, 0, 230));
  // Planned cells (blue) and the smoothed path (yellow, drawn over them) are both visible.
  int blue = 0, yellow = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      blue += img.at<cv::Vec3b>(r, c) == cv::Vec3b(60, 90, 255);
      yellow += img.at<cv::Vec3b>(r, c) == cv::Vec3b(255, 220, 0);
    }
  EXPECT_GT(blue, 0);
  EXPECT_GT(yellow, 0);
}

TEST(RenderControlDebug, RejectsARecordWithoutBev) {
  EXPECT_THROW(renderControlDebug(ControlOutput{}, BevConfig{}), Error);
  test::Scene s;
  const Intrinsics k = Intrinsics::fromConfig(CameraConfig{});
  TangoController c(TangoControllerConfig{}, k);
  EXPECT_THROW(renderControlDebug(c.step(test::render(s, k).input()), BevConfig{}, 0), Error);
}

}  // namespace
}  // namespace tango::control
