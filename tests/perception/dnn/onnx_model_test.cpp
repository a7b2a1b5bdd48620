#include "perception/dnn/onnx_model.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fmt/format.h>

#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"
#include "test_util.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;

TEST(OnnxModel, RunsAndChecksShapes) {
  const OnnxModel m(test::testModel("depth_anything.onnx"), "Depth", {"image"}, {"depth"});
  const auto out = m.run({cv::Mat({1, 3, 392, 518}, CV_32F, cv::Scalar(0))});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(blobShape(out[0]), (std::vector<int>{1, 392, 518}));
  EXPECT_NEAR(out[0].ptr<float>()[0], 2.0, 1e-6);  // the fake's bias through its relu
  EXPECT_NO_THROW(m.requireShape(0, out[0], {1, -1, 518}));
  expectErrorContaining([&] { m.requireShape(0, out[0], {1, 392, 517}); },
                        {"Depth model", "depth_anything.onnx", "output 'depth' has shape [1,392,518]",
                         "expected [1,392,517]"});
  expectErrorContaining([&] { m.run({}); }, {"0 inputs given, expected 1"});
  EXPECT_EQ(m.describe(), fmt::format("Depth model '{}'", test::testModel("depth_anything.onnx")));
}

TEST(OnnxModel, LoadErrorsNameTheFile) {
  expectErrorContaining([] { OnnxModel("/no/such.onnx", "X", {}, {}); }, {"X model '/no/such.onnx'", "no such file"});
  const auto dir = test::tempDir("onnx");
  test::writeBytes(dir / "garbage.onnx", std::string(64, '\x07'));
  expectErrorContaining([&] { OnnxModel((dir / "garbage.onnx").string(), "X", {}, {}); },
                        {"garbage.onnx", "not an ONNX model OpenCV"});
  expectErrorContaining([&] { OnnxModel(dir.string(), "X", {}, {}); }, {"no such file"});  // a folder
  const std::string model = test::testModel("clip_image.onnx");
  expectErrorContaining([&] { OnnxModel(model, "CLIP", {"pixel_values"}, {"embedding"}); },
                        {"clip_image.onnx", "no input 'pixel_values'"});
  expectErrorContaining([&] { OnnxModel(model, "CLIP", {"image"}, {"image_embeds"}); },
                        {"clip_image.onnx", "no output 'image_embeds'", "its outputs: embedding"});
}

TEST(OnnxModel, ForwardFailureNamesFileAndInputShape) {
  const OnnxModel m(test::testModel("depth_anything.onnx"), "Depth", {"image"}, {"depth"});
  expectErrorContaining([&] { m.run({cv::Mat({1, 3, 28, 28}, CV_32F, cv::Scalar(0))}); },
                        {"depth_anything.onnx", "forward failed", "image [1,3,28,28]"});
}

TEST(OnnxModel, PrepareToolMakesBroadcastsRunOnOpenCv46) {
  // OpenCV 4.6 has no broadcasting Mul/Add: [1,5,8] * [8] fails at forward time ...
  const std::string raw = test::testModel("broadcast.onnx");
  const cv::Mat x({1, 5, 8}, CV_32F, cv::Scalar(2));
  const OnnxModel bad(raw, "Broadcast", {"x"}, {"y"});
  EXPECT_THROW(bad.run({x}), Error);
  // ... and runs once tools/prepare_onnx_opencv46.py has pre-broadcast the constants.
  const auto out = test::tempDir("prepared") / "prepared.onnx";
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' '{}' > /dev/null",
                                      (test::sourceDir() / "tools" / "prepare_onnx_opencv46.py").string(), raw,
                                      out.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat y = OnnxModel(out.string(), "Broadcast", {"x"}, {"y"}).run({x})[0];
  ASSERT_EQ(blobShape(y), (std::vector<int>{1, 5, 8}));
  for (int t = 0; t < 5; ++t)
    for (int c = 0; c < 8; ++c) EXPECT_FLOAT_EQ(y.ptr<float>(0, t)[c], 2.f * c + 1.f);
}

TEST(OnnxModel, NormalizedBlobLayoutAndSwap) {
  cv::Mat img(2, 3, CV_8UC3, cv::Scalar(255, 0, 51));
  const cv::Mat b = normalizedBlob({img, img}, {0.5f, 0.f, 0.f}, {0.5f, 1.f, 1.f});
  EXPECT_EQ(blobShape(b), (std::vector<int>{2, 3, 2, 3}));
  EXPECT_FLOAT_EQ(b.ptr<float>(1, 0)[5], 1.f);  // (1 - 0.5) / 0.5
  EXPECT_FLOAT_EQ(b.ptr<float>(1, 2)[0], 0.2f);
  const cv::Mat s = normalizedBlob({img}, {0, 0, 0}, {1, 1, 1}, true);
  EXPECT_FLOAT_EQ(s.ptr<float>(0, 0)[0], 0.2f);  // B in the R slot
  EXPECT_FLOAT_EQ(blobPlane(s, 2).at<float>(1, 2), 1.f);
  EXPECT_THROW(normalizedBlob({img, cv::Mat(2, 2, CV_8UC3)}, {0, 0, 0}, {1, 1, 1}), Error);
  EXPECT_THROW(normalizedBlob({}, {0, 0, 0}, {1, 1, 1}), Error);
  EXPECT_THROW(blobPlane(s, 3), Error);
}

}  // namespace
}  // namespace tango::perception
