#include "nav/step_panel.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "nav_fixtures.hpp"

namespace tango::nav {
namespace {

StepPanelInputs makeInputs() {
  StepPanelInputs in;
  in.rgb = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 200, 30));
  in.instances = cv::Mat(24, 32, CV_32SC1, cv::Scalar(3));
  in.goal_mask = cv::Mat(24, 32, CV_32FC1, cv::Scalar(99.f));
  in.goal_mask(cv::Rect(0, 0, 8, 8)).setTo(2.f);
  in.traversable = cv::Mat(24, 32, CV_8UC1, cv::Scalar(1));
  in.caption = "step 1";
  return in;
}

TEST(StepPanel, IsThreeByTwoTiles) {
  const cv::Mat panel = composeStepPanel(makeInputs());
  EXPECT_EQ(panel.cols, 3 * 32);
  EXPECT_EQ(panel.rows, 2 * 24);
  // Unknown goal-mask pixels are grey; the low-cost corner is not.
  const cv::Mat g = colorizeGoalMask(makeInputs().goal_mask);
  EXPECT_EQ(g.at<cv::Vec3b>(20, 30), cv::Vec3b(90, 90, 90));
  EXPECT_NE(g.at<cv::Vec3b>(2, 2), cv::Vec3b(90, 90, 90));
  StepPanelInputs bad = makeInputs();
  bad.rgb = cv::Mat();
  EXPECT_THROW(composeStepPanel(bad), Error);
}

TEST(StepPanel, SixthTileShowsTheLocalisedTeachImageAndTheLostFlag) {
  StepPanelInputs in = makeInputs();
  const cv::Size size(160, 120);  // big enough for the flag
  in.rgb = cv::Mat(size, CV_8UC3, cv::Scalar(10, 200, 30));
  in.instances = cv::Mat();
  in.goal_mask = cv::Mat();
  in.traversable = cv::Mat();
  in.teach_rgb = cv::Mat(size, CV_8UC3, cv::Scalar(200, 20, 40));  // RGB
  in.teach_caption = "localised: teach image 7";
  const cv::Mat found = composeStepPanel(in);
  const cv::Point middle(2 * size.width + size.width / 2, size.height + size.height / 2);
  EXPECT_EQ(found.at<cv::Vec3b>(middle), cv::Vec3b(40, 20, 200));  // the teach image, BGR
  const cv::Point flag(3 * size.width - 10, size.height + 48);      // inside the LOST box, off its text
  EXPECT_EQ(found.at<cv::Vec3b>(flag), cv::Vec3b(40, 20, 200));     // not lost: no flag
  in.lost = true;
  EXPECT_EQ(composeStepPanel(in).at<cv::Vec3b>(flag), cv::Vec3b(0, 0, 200));  // red flag
  in.teach_rgb = cv::Mat(size, CV_8UC1);
  EXPECT_THROW(composeStepPanel(in), Error);
}

TEST(StepPanel, OfANavigatorStepShowsItsSegmentsAndBev) {
  const test::NavFixture f = test::makeNavFixture(8);
  Navigator nav(test::gtTopologicalConfig(f), f.map, NavGoal::instance(f.run.goal_instance_id), {&f.categories}, 0);
  const Observation obs = topomap::renderSyntheticView(f.run, 0);
  NavFrame frame;
  frame.image = obs.rgb;
  frame.depth = obs.depth;
  frame.instances = obs.instances;
  const NavStep s = nav.step(frame);
  const cv::Mat panel = navStepPanel(s, obs.rgb, cv::Mat(), nav.config().tango.bev, "step 0");
  EXPECT_EQ(panel.cols, 3 * obs.rgb.cols);
  EXPECT_EQ(panel.rows, 2 * obs.rgb.rows);
  // The segments tile (top middle) is coloured, not the empty tile's grey.
  EXPECT_NE(panel.at<cv::Vec3b>(obs.rgb.rows / 2, obs.rgb.cols + obs.rgb.cols / 2), cv::Vec3b(40, 40, 40));
}

}  // namespace
}  // namespace tango::nav
