#include "perception/dnn/depth_anything.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>

#include "core/config.hpp"
#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;

DepthAnythingConfig config() {
  DepthAnythingConfig c;
  c.model = test::testModel("depth_anything.onnx");
  return c;
}

// What tools/make_test_models.py's fake computes for one RGB colour:
// relu(0.5 nR + 0.25 nG + 0.125 nB + 2) with ImageNet-normalised planes.
double fakeOutput(double r, double g, double b) {
  const double nr = (r / 255 - 0.485) / 0.229, ng = (g / 255 - 0.456) / 0.224, nb = (b / 255 - 0.406) / 0.225;
  return std::max(0.0, 0.5 * nr + 0.25 * ng + 0.125 * nb + 2.0);
}

Observation halves() {
  Observation obs;
  obs.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0));
  obs.rgb.colRange(0, 160).setTo(cv::Scalar(200, 100, 50));
  return obs;
}

TEST(DepthAnything, KeepAspectSizeMatchesTheReference) {
  // docs/reference.md §5: 240x320 -> 392x518 (scale 1.619 -> 388.5 rows -> 28 * 14).
  EXPECT_EQ(keepAspectInputSize({320, 240}, {518, 392}, 14), cv::Size(518, 392));
  EXPECT_EQ(keepAspectInputSize({640, 480}, {518, 392}, 14), cv::Size(518, 392));
  EXPECT_EQ(keepAspectInputSize({100, 100}, {518, 392}, 14), cv::Size(392, 392));
}

TEST(DepthAnything, AlignCornersResizeKeepsCorners) {
  cv::Mat src = (cv::Mat_<float>(1, 3) << 0, 10, 20);
  const cv::Mat dst = resizeAlignCorners(src, {5, 1});
  // Corner centres coincide, so samples are at 0, 0.5, 1, 1.5, 2 source pixels.
  for (int c = 0; c < 5; ++c) EXPECT_NEAR(dst.at<float>(0, c), 5.0f * c, 1e-4);
}

TEST(DepthAnything, MetricOutputIsScaledAndResizedBack) {
  const auto source = makeDepthAnything(config(), {320, 240});
  const cv::Mat d = source->depth(halves());
  ASSERT_EQ(d.type(), CV_32FC1);
  ASSERT_EQ(d.size(), cv::Size(320, 240));
  const double left = 0.44 * fakeOutput(200, 100, 50), right = 0.44 * fakeOutput(0, 0, 0);
  for (int r : {0, 120, 239}) {
    for (int c : {0, 80, 150}) EXPECT_NEAR(d.at<float>(r, c), left, 1e-5);
    for (int c : {170, 250, 319}) EXPECT_NEAR(d.at<float>(r, c), right, 1e-5);
  }
}

TEST(DepthAnything, InverseOutputAndBilinearResize) {
  DepthAnythingConfig c = config();
  c.output = DepthOutput::kInverse;
  c.inverse_scale = 2.0;
  c.inverse_shift = 0.5;
  c.resize = DepthResize::kBilinear;
  const cv::Mat d = makeDepthAnything(c, {320, 240})->depth(halves());
  EXPECT_NEAR(d.at<float>(100, 40), 1.0 / (2.0 * fakeOutput(200, 100, 50) + 0.5), 1e-5);
  EXPECT_NEAR(d.at<float>(100, 300), 1.0 / (2.0 * fakeOutput(0, 0, 0) + 0.5), 1e-5);
}

TEST(DepthAnything, InvalidValuesBecomeUnknown) {
  DepthAnythingConfig c = config();
  cv::Mat out = (cv::Mat_<float>(1, 4) << -1.f, NAN, 0.f, 2.f);
  cv::Mat d = depthFromOutput(out, {4, 1}, c);
  EXPECT_EQ(d.at<float>(0, 0), 0.f);
  EXPECT_EQ(d.at<float>(0, 1), 0.f);
  EXPECT_EQ(d.at<float>(0, 2), 0.f);
  EXPECT_NEAR(d.at<float>(0, 3), 0.88f, 1e-6);
  c.output = DepthOutput::kInverse;
  d = depthFromOutput(out, {4, 1}, c);
  EXPECT_EQ(d.at<float>(0, 0), 0.f);  // negative disparity
  EXPECT_EQ(d.at<float>(0, 2), 0.f);  // infinitely far
  EXPECT_NEAR(d.at<float>(0, 3), 0.5f, 1e-6);
}

TEST(DepthAnything, BadModelsAndInputs) {
  DepthAnythingConfig c = config();
  c.model = test::testModel("fastsam.onnx");
  expectErrorContaining([&] { makeDepthAnything(c, {320, 240}); }, {"fastsam.onnx", "no output 'depth'"});
  c = config();
  c.keep_aspect = false;
  c.input_width = 392;  // the fake is exported for 392x518
  expectErrorContaining([&] { makeDepthAnything(c, {320, 240}); },
                        {"depth_anything.onnx", "forward failed", "[1,3,392,392]"});
  c = config();
  c.input_width = 500;
  expectErrorContaining([&] { makeDepthAnything(c, {320, 240}); }, {"multiples of 14"});
  c = config();
  EXPECT_THROW(applyOverrides(c, {"output=disparity"}), Error);
  const auto source = makeDepthAnything(config(), {320, 240});
  EXPECT_THROW(source->depth(Observation{}), Error);
}

}  // namespace
}  // namespace tango::perception
