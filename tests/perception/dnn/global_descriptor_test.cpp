#include "perception/dnn/global_descriptor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"
#include "perception/perception_config.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;

GlobalDescriptorConfig config(const std::string& model = "global_descriptor.onnx") {
  GlobalDescriptorConfig c;
  c.model = test::testModel(model);
  return c;
}

Observation uniform(cv::Scalar rgb, cv::Size size = {320, 240}) {
  Observation obs;
  obs.rgb = cv::Mat(size, CV_8UC3, rgb);
  return obs;
}

double dot(const std::vector<float>& a, const std::vector<float>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

TEST(GlobalDescriptor, IsTheNetsPooledOutputAtUnitLength) {
  const auto describer = makeOnnxGlobalDescriber(config());
  // ImageNet-normalised (200, 40, 180): R and B above the mean, G below.
  const double nr = (200 / 255.0 - 0.485) / 0.229, ng = (40 / 255.0 - 0.456) / 0.224,
               nb = (180 / 255.0 - 0.406) / 0.225;
  const auto d = describer->describe(uniform({200, 40, 180}), FrameFeatures{});
  ASSERT_EQ(d.size(), 16u);
  EXPECT_NEAR(dot(d, d), 1.0, 1e-5);
  // Channels 0-2 are relu(R, G, B), 3-5 relu(-R, -G, -B) (tools/make_test_models.py). The
  // tolerance is OpenCV's float sum of 76 800 pixels in the average pool (~0.1 % here).
  EXPECT_NEAR(d[0] / d[2], nr / nb, 5e-3);
  EXPECT_EQ(d[1], 0.f);
  EXPECT_NEAR(d[4] / d[0], -ng / nr, 5e-3);
  EXPECT_EQ(d[3], 0.f);
  EXPECT_EQ(d[5], 0.f);
}

TEST(GlobalDescriptor, SimilarFramesAreCloserThanDifferentOnesAndAnySizeIsResized) {
  const auto describer = makeOnnxGlobalDescriber(config());
  const auto red = describer->describe(uniform({200, 30, 30}), FrameFeatures{});
  const auto reddish = describer->describe(uniform({190, 40, 35}, {640, 480}), FrameFeatures{});
  const auto blue = describer->describe(uniform({30, 30, 200}), FrameFeatures{});
  EXPECT_GT(dot(red, reddish), 0.99);
  EXPECT_LT(dot(red, blue), dot(red, reddish) - 0.1);
  EXPECT_EQ(describer->describe(uniform({200, 30, 30}), FrameFeatures{}), red);  // deterministic
}

TEST(GlobalDescriptor, ThroughThePerceptionFactory) {
  PerceptionConfig pc;
  pc.place = PlaceBackend::kDnn;
  pc.dnn.global_descriptor = config();
  EXPECT_TRUE(trainPlaceVocabulary(pc, {}).empty());  // nothing to learn from the map
  const auto d = makePlaceDescriber(pc, {}, cv::Mat())->describe(uniform({10, 200, 10}), FrameFeatures{});
  EXPECT_EQ(d.size(), 16u);
}

TEST(GlobalDescriptor, RejectsBadModelsAndInputs) {
  expectErrorContaining([] { makeOnnxGlobalDescriber(config("missing.onnx")); }, {"missing.onnx"});
  expectErrorContaining([] { makeOnnxGlobalDescriber(config("global_descriptor_names.onnx")); }, {"descriptor"});
  expectErrorContaining([] { makeOnnxGlobalDescriber(config("global_descriptor_shape.onnx")); },
                        {"global descriptor", "[1,16,240,320]"});
  GlobalDescriptorConfig bad = config();
  bad.input_width = 4;
  EXPECT_THROW(bad.validate(), Error);
  bad = config();
  bad.model = "";
  EXPECT_THROW(bad.validate(), Error);
  const auto describer = makeOnnxGlobalDescriber(config());
  Observation grey;
  grey.rgb = cv::Mat(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(describer->describe(grey, FrameFeatures{}), Error);
  cv::Mat nan(1, 4, CV_32F, cv::Scalar(1));
  nan.at<float>(0, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(unitGlobalDescriptor(nan), Error);
  EXPECT_THROW(unitGlobalDescriptor(cv::Mat(2, 4, CV_32F, cv::Scalar(1))), Error);
  const std::vector<float> zero = unitGlobalDescriptor(cv::Mat(1, 4, CV_32F, cv::Scalar(0)));
  EXPECT_EQ(dot(zero, zero), 0.0);
}

}  // namespace
}  // namespace tango::perception
