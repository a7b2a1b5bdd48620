#include "perception/dnn/fastsam_segmenter.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/test_models.hpp"
#include "test_util.hpp"

namespace tango::perception {
namespace {

using test::expectErrorContaining;
using test::testModel;

// The rectangles tools/make_test_models.py's fake FastSAM knows (image coordinates);
// edges on multiples of 8 image px land on 4-px prototype cells after the 1.5x letterbox.
const cv::Rect kRed(64, 48, 80, 48);
const cv::Rect kGreen(160, 128, 144, 80);

Observation twoRectangles() {
  Observation obs;
  obs.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0));
  obs.rgb(kRed).setTo(cv::Scalar(255, 0, 0));
  obs.rgb(kGreen).setTo(cv::Scalar(0, 255, 0));
  return obs;
}

FastSamConfig config() {
  FastSamConfig c;
  c.model = testModel("fastsam.onnx");
  return c;
}

TEST(FastSamLetterbox, MatchesUltralyticsAt240x320) {
  // Spec §4.2 step 5: scale 1.5 -> 360x480, padded to 384x480 with 12 rows on top.
  const Letterbox b = letterboxGeometry({320, 240}, 480, false);
  EXPECT_DOUBLE_EQ(b.scale, 1.5);
  EXPECT_EQ(b.resized, cv::Size(480, 360));
  EXPECT_EQ(b.input, cv::Size(480, 384));
  EXPECT_EQ(b.top, 12);
  EXPECT_EQ(b.left, 0);
  const Letterbox sq = letterboxGeometry({320, 240}, 480, true);
  EXPECT_EQ(sq.input, cv::Size(480, 480));
  EXPECT_EQ(sq.top, 60);
}

TEST(FastSamSegmenter, YieldsTheKnownMasksInImageCoordinates) {
  const auto seg = makeFastSamSegmenter(config(), {320, 240});
  const Segments s = seg->segment(twoRectangles());
  s.validate();
  // 4 detections in the model: the duplicate of red goes in NMS, the weak one below 0.5.
  ASSERT_EQ(s.size(), 2u);
  // Exactly the rectangles, less one pixel at each corner: there the bilinear upsampling
  // of the 4-px prototype cells (ultralytics process_mask) dips below 0.5 (0.625^2 < 0.5).
  for (auto [i, rect] : {std::pair{0, kGreen}, std::pair{1, kRed}}) {  // larger first
    EXPECT_EQ(s.items[i].bbox, rect);
    EXPECT_EQ(s.items[i].area, rect.area() - 4);
    cv::Mat expected(240, 320, CV_8UC1, cv::Scalar(0));
    expected(rect).setTo(255);
    EXPECT_EQ(cv::countNonZero(s.fullMask(i) != expected), 4);
  }
  EXPECT_NEAR(s.items[1].centroid.x(), 64 + 39.5, 1e-4);
  EXPECT_NEAR(s.items[1].centroid.y(), 48 + 23.5, 1e-4);
}

TEST(FastSamSegmenter, ReferencePaddingQuirkSquashesMasks) {
  FastSamConfig c = config();
  c.reference_padding = true;
  const Segments s = makeFastSamSegmenter(c, {320, 240})->segment(twoRectangles());
  ASSERT_EQ(s.size(), 2u);
  // The padded 384-row array is squeezed into 240 rows (nearest, src = (r + 0.5) * 1.6):
  // red's input rows 84..155 become image rows 52..96 instead of 48..95.
  EXPECT_EQ(s.items[1].bbox.y, 52);
  EXPECT_EQ(s.items[1].bbox.height, 45);
  EXPECT_EQ(s.items[1].bbox.x, kRed.x);
}

TEST(FastSamSegmenter, SwapRbFeedsBlueIntoTheRedSlot) {
  FastSamConfig c = config();
  c.swap_rb = true;
  // With the quirk the red rectangle reaches the net as blue: prototype 0 (red) is empty.
  const Segments s = makeFastSamSegmenter(c, {320, 240})->segment(twoRectangles());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.items[0].bbox, kGreen);
}

TEST(FastSamSegmenter, HighConfidenceLeavesNoSegments) {
  FastSamConfig c = config();
  c.confidence = 0.95;
  const Segments s = makeFastSamSegmenter(c, {320, 240})->segment(twoRectangles());
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.width, 320);
}

TEST(FastSamSegmenter, Deterministic) {
  const auto seg = makeFastSamSegmenter(config(), {320, 240});
  const Segments a = seg->segment(twoRectangles()), b = seg->segment(twoRectangles());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(cv::countNonZero(a.fullMask(i) != b.fullMask(i)), 0);
}

TEST(FastSamSegmenter, DecodeKeepsClassesApartInNms) {
  // Two identical boxes of different classes both survive; same class, one survives.
  cv::Mat out({1, 4 + 2 + 32, 3}, CV_32F, cv::Scalar(0));
  auto set = [&](int a, std::initializer_list<float> v) {
    int r = 0;
    for (float x : v) out.ptr<float>(0, r++)[a] = x;
  };
  set(0, {50, 50, 20, 20, 0.9f, 0.f});
  set(1, {50, 50, 20, 20, 0.f, 0.8f});
  set(2, {51, 50, 20, 20, 0.7f, 0.f});
  const auto d = decodeDetections(out, 32, 0.5, 0.7, 300);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_FLOAT_EQ(d[0].score, 0.9f);
  EXPECT_EQ(d[1].class_id, 1);
  EXPECT_FLOAT_EQ(d[0].box.x, 40.f);
  EXPECT_EQ(decodeDetections(out, 32, 0.5, 0.7, 1).size(), 1u);
}

TEST(FastSamSegmenter, BadModelsNameTheFileAndTheMismatch) {
  FastSamConfig c = config();
  c.model = "/nonexistent/fastsam.onnx";
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"/nonexistent/fastsam.onnx", "no such file"});
  const auto dir = test::tempDir("models");
  c.model = (dir / "corrupt.onnx").string();
  test::writeBytes(dir / "corrupt.onnx", "this is not a protobuf");
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"corrupt.onnx", "not an ONNX model"});
  c.model = (dir / "empty.onnx").string();
  test::writeBytes(dir / "empty.onnx", "");
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"empty.onnx", "empty"});
  c.model = testModel("fastsam_names.onnx");
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); },
                        {"fastsam_names.onnx", "no output 'output0'", "out0"});
  c.model = testModel("fastsam_shape.onnx");
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); },
                        {"fastsam_shape.onnx", "output1", "[1,16,96,120]", "expected [1,32,96,120]"});
  // A model exported for 384x480 cannot take a 480x480 (square) letterbox.
  c = config();
  c.square = true;
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"fastsam.onnx"});
  // The depth model has neither the input nor the outputs.
  c.model = testModel("depth_anything.onnx");
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"depth_anything.onnx", "output0"});
}

TEST(FastSamSegmenter, RejectsBadInputAndConfig) {
  const auto seg = makeFastSamSegmenter(config(), {320, 240});
  Observation gray;
  gray.rgb = cv::Mat(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(seg->segment(gray), Error);
  EXPECT_THROW(seg->segment(Observation{}), Error);
  FastSamConfig c = config();
  c.imgsz = 500;
  expectErrorContaining([&] { makeFastSamSegmenter(c, {320, 240}); }, {"imgsz = 500"});
  c = config();
  c.iou = 1.5;
  EXPECT_THROW(makeFastSamSegmenter(c, {320, 240}), Error);
}

}  // namespace
}  // namespace tango::perception
