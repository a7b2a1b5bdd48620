#include "perception/dnn/fastsam_segmenter.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  // docs/reference.md §4.2 step 5: scale 1.5 -> 360x480, padded to 384x480 with 12 rows on top.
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

// The obvious full-size pipeline (ultralytics process_mask + un-letterbox), as an oracle
// for assembleSegments, which only evaluates a window around each box.
cv::Mat fullSizeMask(const Detection& d, const cv::Mat& protos, const Letterbox& box, cv::Size image) {
  const int mh = protos.size[2], mw = protos.size[3];
  cv::Mat prob(mh, mw, CV_32F, cv::Scalar(0));
  for (int r = 0; r < mh; ++r)
    for (int c = 0; c < mw; ++c) {
      const double x = c * 4.0, y = r * 4.0;  // crop test in input pixels (cell index * 4)
      if (x < d.box.x || x >= d.box.x + d.box.width || y < d.box.y || y >= d.box.y + d.box.height) continue;
      float logit = 0;
      for (int k = 0; k < 32; ++k) logit += d.coeffs[k] * protos.ptr<float>(0, k)[r * mw + c];
      prob.at<float>(r, c) = 1.f / (1.f + std::exp(-logit));
    }
  cv::Mat up, at_image;
  cv::resize(prob, up, box.input, 0, 0, cv::INTER_LINEAR);
  cv::resize(up(cv::Rect(cv::Point(box.left, box.top), box.resized)), at_image, image, 0, 0, cv::INTER_LINEAR);
  return at_image > 0.5;
}

TEST(FastSamSegmenter, WindowedAssemblyMatchesFullSizeResize) {
  cv::RNG rng(11);
  cv::Mat protos({1, 32, 96, 120}, CV_32F);
  rng.fill(protos, cv::RNG::NORMAL, 0, 1);
  const Letterbox box = letterboxGeometry({320, 240}, 480, false);
  int compared = 0, differing = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Detection d;
    const float x = rng.uniform(-20.f, 460.f), y = rng.uniform(-20.f, 360.f);
    d.box = cv::Rect2f(x, y, rng.uniform(5.f, 200.f), rng.uniform(5.f, 200.f));
    d.coeffs.resize(32);
    for (auto& c : d.coeffs) c = static_cast<float>(rng.gaussian(0.5));
    const Segments s = assembleSegments({d}, protos, box, {320, 240}, FastSamConfig{});
    const cv::Mat expected = fullSizeMask(d, protos, box, {320, 240});
    const cv::Mat got = s.empty() ? cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)) : s.fullMask(0);
    compared += cv::countNonZero(expected);
    differing += cv::countNonZero(got != expected);
  }
  ASSERT_GT(compared, 10000);
  // warpAffine and resize round their fixed-point weights differently: allow pixels whose
  // probability is within a rounding step of 0.5, nothing more (0 of 37583 with OpenCV 4.6).
  EXPECT_LE(differing, compared / 1000) << differing << " of " << compared;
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
