// Per-frame latency of the classical perception back-ends at 320×240 on one core:
// segmentation (and its graph step against OpenCV's), feature extraction (SIFT, ORB),
// matching a pair (mutual ratio test, F-RANSAC, segment votes), the VLAD place
// descriptor and geometric traversability. Inputs are the synthetic
// scenes of the tests (textured rectangles, a nearby second view, an analytic floor).
// Run: ./build/bench/bench_classical --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/segmentation.hpp>

#include "../tests/perception/classical_fixtures.hpp"
#include "perception/classical/descriptor_knn.hpp"
#include "perception/classical/feature_matcher.hpp"
#include "perception/classical/geometric_traversability.hpp"
#include "perception/classical/felzenszwalb.hpp"
#include "perception/classical/graph_segmenter.hpp"
#include "perception/classical/vlad.hpp"
#include "perception/perception_config.hpp"

namespace tango::perception {
namespace {

struct Pair {
  test::SyntheticScene a = test::rectangleScene(1);
  test::SyntheticScene b = test::warpScene(a, test::nearbyView());
  Segments sa = graphSegment(a.rgb, {});
  Segments sb = graphSegment(b.rgb, {});
};
const Pair& pair() {
  static const Pair p;
  return p;
}

void BM_GraphSegment(benchmark::State& state) {
  const auto seg = makeGraphSegmenter({});
  const Observation obs{pair().a.rgb, {}, {}};
  for (auto _ : state) benchmark::DoNotOptimize(seg->segment(obs));
}
BENCHMARK(BM_GraphSegment)->Unit(benchmark::kMillisecond);

// The graph segmentation step alone on the blurred Lab image: tango's (radix-sorted edges)
// against the OpenCV ximgproc implementation the segmenter used before (Arg 1, baseline).
void BM_Felzenszwalb(benchmark::State& state) {
  const GraphSegmenterConfig config;
  cv::Mat f, lab, blurred;
  pair().a.rgb.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_RGB2Lab);
  cv::GaussianBlur(lab, blurred, cv::Size(0, 0), config.sigma);
  const auto opencv = cv::ximgproc::segmentation::createGraphSegmentation(config.sigma, static_cast<float>(config.k),
                                                                          config.graph_min_size_px);
  cv::Mat labels;
  for (auto _ : state) {
    if (state.range(0))
      opencv->processImage(lab, labels);  // blurs inside
    else
      labels = felzenszwalbLabels(blurred, config.k, config.graph_min_size_px);
    benchmark::DoNotOptimize(labels.data);
  }
  state.SetLabel(state.range(0) ? "OpenCV ximgproc (baseline, incl. its blur)" : "tango");
}
BENCHMARK(BM_Felzenszwalb)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

FeatureMatcherConfig featureConfig(int64_t orb) {
  FeatureMatcherConfig c;
  c.feature = orb ? FeatureKind::kOrb : FeatureKind::kSift;
  return c;
}

void BM_ExtractFeatures(benchmark::State& state) {
  const auto matcher = makeFeatureMatcher(featureConfig(state.range(0)));
  const Observation obs{pair().a.rgb, {}, {}};
  std::size_t n = 0;
  for (auto _ : state) {
    const auto f = matcher->extract(obs, pair().sa);
    n = static_cast<const KeypointFeatures&>(*f).keypoints.size();
  }
  state.SetLabel(fmt::format("{} {} keypoints", state.range(0) ? "orb" : "sift", n));
}
BENCHMARK(BM_ExtractFeatures)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MatchPair(benchmark::State& state) {
  const auto matcher = makeFeatureMatcher(featureConfig(state.range(0)));
  const auto fa = matcher->extract(Observation{pair().a.rgb, {}, {}}, pair().sa);
  const auto fb = matcher->extract(Observation{pair().b.rgb, {}, {}}, pair().sb);
  std::size_t n = 0;
  for (auto _ : state) n = matcher->match(*fa, pair().sa, *fb, pair().sb, true).size();
  state.SetLabel(fmt::format("{} {} segment matches", state.range(0) ? "orb" : "sift", n));
}
BENCHMARK(BM_MatchPair)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Two nearest neighbours both ways for 1000 × 1000 descriptors: tango's one-pass scan
// against the baseline it replaced, two cv::BFMatcher::knnMatch(k = 2) calls.
// Arg 0: SIFT-like (128 floats), 1: ORB-like (32 bytes); second arg 1 = BFMatcher.
cv::Mat knnDescriptors(bool orb, std::uint64_t seed) {
  return orb ? test::randomDescriptors(1000, 32, CV_8UC1, seed) : test::randomDescriptors(1000, 128, CV_32FC1, seed);
}

void BM_TwoNearestBothWays(benchmark::State& state) {
  const bool orb = state.range(0) != 0, opencv = state.range(1) != 0;
  const cv::Mat a = knnDescriptors(orb, 1), b = knnDescriptors(orb, 2);
  const cv::BFMatcher bf(orb ? cv::NORM_HAMMING : cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> ab, ba;
  for (auto _ : state) {
    if (opencv) {
      bf.knnMatch(a, b, ab, 2);
      bf.knnMatch(b, a, ba, 2);
    } else {
      benchmark::DoNotOptimize(twoNearestBothWays(a, b));
    }
  }
  state.SetLabel(fmt::format("{} {}", orb ? "orb" : "sift", opencv ? "BFMatcher x2 (baseline)" : "tango one pass"));
}
BENCHMARK(BM_TwoNearestBothWays)->Args({0, 1})->Args({0, 0})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kMillisecond);

// VLAD place descriptor of one frame (32 words) and ranking it against a 150-image map.
void BM_VladDescribe(benchmark::State& state) {
  PerceptionConfig pc = perceptionPreset("classical");
  pc.classical.matcher = featureConfig(state.range(0));
  const auto matcher = makeFeatureMatcher(pc.classical.matcher);
  const auto fa = matcher->extract(Observation{pair().a.rgb, {}, {}}, pair().sa);
  const auto fb = matcher->extract(Observation{pair().b.rgb, {}, {}}, pair().sb);
  const auto describer = makePlaceDescriber(pc, {}, trainPlaceVocabulary(pc, {fa, fb}));
  for (auto _ : state) benchmark::DoNotOptimize(describer->describe({}, *fa));
  state.SetLabel(state.range(0) ? "orb" : "sift");
}
BENCHMARK(BM_VladDescribe)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_GeometricTraversability(benchmark::State& state) {
  const CameraConfig camera;
  const cv::Mat depth = test::floorDepth(camera, nullptr);
  GeometricTraversabilityConfig config;
  config.refine_plane = state.range(0) != 0;
  const auto trav = makeGeometricTraversability(config, camera);
  const Observation obs{cv::Mat(depth.size(), CV_8UC3, cv::Scalar(0)), depth, {}};
  const Segments& segs = pair().sa;  // any 320×240 segmentation: majority vote cost
  for (auto _ : state) benchmark::DoNotOptimize(trav->traversable(obs, segs, depth));
  state.SetLabel(config.refine_plane ? "RANSAC refine + majority" : "prior plane + majority");
}
BENCHMARK(BM_GeometricTraversability)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tango::perception

#include "one_core_main.hpp"
