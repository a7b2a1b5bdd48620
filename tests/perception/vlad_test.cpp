#include "perception/classical/vlad.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/config.hpp"
#include "core/error.hpp"
#include "perception/classical/feature_matcher.hpp"
#include "perception/classical_fixtures.hpp"
#include "perception/gt/gt_backends.hpp"
#include "perception/perception_config.hpp"

namespace tango::perception {
namespace {

double dot(const std::vector<float>& a, const std::vector<float>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

std::shared_ptr<const FrameFeatures> siftOf(const cv::Mat& rgb) {
  return makeFeatureMatcher({})->extract(Observation{rgb, {}, {}}, Segments{});
}

TEST(Vlad, InputUnpacksBinaryDescriptorsAndNormalisesFloatOnes) {
  cv::Mat orb(1, 2, CV_8UC1);
  orb.at<std::uint8_t>(0, 0) = 0b10000001;
  orb.at<std::uint8_t>(0, 1) = 0b00000010;
  const cv::Mat bits = vladInput(orb);
  ASSERT_EQ(bits.cols, 16);
  // Three bits set, most significant first: positions 0, 7 and 14, each 1 / sqrt(3) after normalising.
  for (int j = 0; j < 16; ++j)
    EXPECT_FLOAT_EQ(bits.at<float>(0, j), (j == 0 || j == 7 || j == 14) ? 1.f / std::sqrt(3.f) : 0.f) << j;
  const cv::Mat sift = vladInput(cv::Mat(2, 4, CV_32F, cv::Scalar(3.0)));
  EXPECT_NEAR(cv::norm(sift.row(1)), 1.0, 1e-6);
  EXPECT_EQ(vladInput(cv::Mat()).rows, 0);
  EXPECT_THROW(vladInput(cv::Mat(2, 4, CV_64F, cv::Scalar(1.0))), Error);
}

TEST(Vlad, VocabularyIsDeterministicAndNeedsEnoughDescriptors) {
  const cv::Mat a = vladInput(test::randomDescriptors(300, 128, CV_32FC1, 1));
  const cv::Mat b = vladInput(test::randomDescriptors(200, 128, CV_32FC1, 2));
  VladConfig config;
  config.words = 8;
  const cv::Mat v1 = trainVladVocabulary({a, b}, config);
  const cv::Mat v2 = trainVladVocabulary({a, b}, config);
  ASSERT_EQ(v1.rows, 8);
  ASSERT_EQ(v1.cols, 128);
  EXPECT_EQ(cv::norm(v1, v2, cv::NORM_INF), 0.0);
  config.seed = 2;  // another seed seeds k-means differently
  EXPECT_GT(cv::norm(v1, trainVladVocabulary({a, b}, config), cv::NORM_INF), 0.0);
  config.words = 600;  // 500 descriptors cannot make 600 words
  config.max_training_descriptors = 1000;
  EXPECT_THROW(trainVladVocabulary({a, b}, config), Error);
  config = {};
  EXPECT_THROW(trainVladVocabulary({a, vladInput(test::randomDescriptors(50, 64, CV_32FC1, 3))}, config), Error);
  config.words = 0;
  EXPECT_THROW(trainVladVocabulary({a}, config), Error);
}

TEST(Vlad, DescriptorIsUnitAndRecognisesTheSamePlace) {
  const auto scene = test::rectangleScene(1);
  const auto near = test::warpScene(scene, test::nearbyView());
  const auto other = test::rectangleScene(7);
  const auto f_scene = siftOf(scene.rgb), f_near = siftOf(near.rgb), f_other = siftOf(other.rgb);
  PerceptionConfig pc = perceptionPreset("classical");
  pc.classical.vlad.words = 16;
  const cv::Mat vocabulary = trainPlaceVocabulary(pc, {f_scene, f_other});
  const auto describer = makePlaceDescriber(pc, {}, vocabulary);
  const auto d_scene = describer->describe({}, *f_scene);
  const auto d_near = describer->describe({}, *f_near);
  const auto d_other = describer->describe({}, *f_other);
  ASSERT_EQ(d_scene.size(), 16u * 128u);
  EXPECT_NEAR(dot(d_scene, d_scene), 1.0, 1e-5);
  // A nearby view of the same rectangles is closer than another scene.
  EXPECT_GT(dot(d_scene, d_near), dot(d_scene, d_other) + 0.1);
  EXPECT_EQ(describer->describe({}, *f_scene), d_scene);  // deterministic
  // A frame without keypoints has the zero descriptor.
  const auto blank = siftOf(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(90)));
  const auto d_blank = describer->describe({}, *blank);
  EXPECT_EQ(dot(d_blank, d_blank), 0.0);
}

TEST(Vlad, RejectsFeaturesWithoutLocalDescriptorsAndWrongWidths) {
  PerceptionConfig pc = perceptionPreset("classical");
  pc.classical.vlad.words = 4;
  const cv::Mat vocabulary = trainVladVocabulary({vladInput(test::randomDescriptors(40, 128, CV_32FC1, 1))},
                                                 pc.classical.vlad);
  const auto describer = makePlaceDescriber(pc, {}, vocabulary);
  const auto gt = makeGtSegmentMatcher()->extract(
      Observation{cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0)), {}, cv::Mat(8, 8, CV_32SC1, cv::Scalar(0))}, Segments{});
  EXPECT_THROW(describer->describe({}, *gt), Error);
  EXPECT_FALSE(placeRecognitionAvailable(pc, {gt}));
  EXPECT_THROW(vladDescriptor(vladInput(test::randomDescriptors(3, 32, CV_8UC1, 1)), vocabulary), Error);
  EXPECT_THROW(makeVladDescriber(cv::Mat()), Error);
  pc.place = PlaceBackend::kNone;
  EXPECT_THROW(makePlaceDescriber(pc, {}, vocabulary), Error);
  EXPECT_THROW(applyOverrides(pc, {"place=bow"}), Error);
}

}  // namespace
}  // namespace tango::perception
