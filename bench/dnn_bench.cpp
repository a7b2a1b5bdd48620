// Pre- and post-processing latency of the ONNX back-ends (src/perception/dnn/) at the
// reference's sizes: FastSAM 240x320 -> 384x480, Depth Anything 392x518, CLIP crops
// 224x224, SuperPoint 768x1024 with 2048 keypoints. The nets are the tiny fakes of
// tools/make_test_models.py (or none at all: post-processing runs on seeded random
// outputs of the real shapes), so the *_Frame numbers time the C++ around the net plus a
// trivial net: they say nothing about real model inference time (docs/models.md).
// Run with --benchmark_repetitions=5 and read the medians.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <unistd.h>

#include "core/error.hpp"
#include "perception/dnn/dnn_backends.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

// The fake models, generated once with the Debian python3-onnx.
const std::filesystem::path& models() {
  static const std::filesystem::path dir = [] {
    const char* src = std::getenv("TANGO_SOURCE_DIR");
    const auto root = src ? std::filesystem::path(src) : std::filesystem::path(__FILE__).parent_path().parent_path();
    const auto out = std::filesystem::temp_directory_path() / fmt::format("tango_bench_models_{}", ::getpid());
    const std::string cmd =
        fmt::format("/usr/bin/python3 '{}' '{}'", (root / "tools" / "make_test_models.py").string(), out.string());
    require(std::system(cmd.c_str()) == 0, "'{}' failed: the dnn benchmark needs python3-onnx", cmd);
    return out;
  }();
  return dir;
}

Observation randomFrame(cv::Size size = {320, 240}) {
  Observation obs;
  obs.rgb = cv::Mat(size, CV_8UC3);
  cv::RNG rng(42);
  rng.fill(obs.rgb, cv::RNG::UNIFORM, 0, 256);
  return obs;
}

// FastSAM outputs at 384x480 with `n` confident, well separated boxes.
std::pair<cv::Mat, cv::Mat> fastSamOutputs(int n) {
  cv::RNG rng(7);
  cv::Mat out0({1, 37, 3780}, CV_32F, cv::Scalar(0));
  cv::Mat protos({1, 32, 96, 120}, CV_32F);
  rng.fill(protos, cv::RNG::NORMAL, 0, 1);
  for (int a = 0; a < n; ++a) {
    const float v[5] = {static_cast<float>(40 + (a % 8) * 55), static_cast<float>(40 + (a / 8) * 50), 50, 45, 0.9f};
    for (int r = 0; r < 5; ++r) out0.ptr<float>(0, r)[a] = v[r];
    for (int r = 5; r < 37; ++r) out0.ptr<float>(0, r)[a] = static_cast<float>(rng.gaussian(1));
  }
  return {out0, protos};
}

void BM_FastSamPreprocess(benchmark::State& state) {
  const Observation obs = randomFrame();
  const Letterbox box = letterboxGeometry(obs.rgb.size(), 480, false);
  for (auto _ : state)
    benchmark::DoNotOptimize(normalizedBlob({letterboxImage(obs.rgb, box)}, {0, 0, 0}, {1, 1, 1}));
}
BENCHMARK(BM_FastSamPreprocess)->Unit(benchmark::kMicrosecond);

void BM_FastSamPostprocess(benchmark::State& state) {
  const auto [out0, protos] = fastSamOutputs(static_cast<int>(state.range(0)));
  const Letterbox box = letterboxGeometry({320, 240}, 480, false);
  const FastSamConfig config;
  for (auto _ : state) {
    const auto d = decodeDetections(out0, 32, config.confidence, config.iou, config.max_detections);
    benchmark::DoNotOptimize(assembleSegments(d, protos, box, {320, 240}, config));
  }
  state.counters["detections"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_FastSamPostprocess)->Arg(10)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_FastSamFrame(benchmark::State& state) {
  FastSamConfig config;
  config.model = (models() / "fastsam.onnx").string();
  const auto seg = makeFastSamSegmenter(config, {320, 240});
  const Observation obs = randomFrame();
  for (auto _ : state) benchmark::DoNotOptimize(seg->segment(obs));
}
BENCHMARK(BM_FastSamFrame)->Unit(benchmark::kMillisecond);

void BM_DepthAnythingPreprocess(benchmark::State& state) {
  const Observation obs = randomFrame();
  for (auto _ : state)
    benchmark::DoNotOptimize(normalizedBlob({resizeAlignCorners(obs.rgb, {518, 392})}, {0.485f, 0.456f, 0.406f},
                                            {0.229f, 0.224f, 0.225f}));
}
BENCHMARK(BM_DepthAnythingPreprocess)->Unit(benchmark::kMicrosecond);

void BM_DepthAnythingPostprocess(benchmark::State& state) {
  cv::Mat out(392, 518, CV_32F);
  cv::RNG(3).fill(out, cv::RNG::UNIFORM, 0.5, 10);
  const DepthAnythingConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(depthFromOutput(out, {320, 240}, config));
}
BENCHMARK(BM_DepthAnythingPostprocess)->Unit(benchmark::kMicrosecond);

void BM_DepthAnythingFrame(benchmark::State& state) {
  DepthAnythingConfig config;
  config.model = (models() / "depth_anything.onnx").string();
  const auto source = makeDepthAnything(config, {320, 240});
  const Observation obs = randomFrame();
  for (auto _ : state) benchmark::DoNotOptimize(source->depth(obs));
}
BENCHMARK(BM_DepthAnythingFrame)->Unit(benchmark::kMillisecond);

// 20 segments: a 5x4 grid of 64x60 boxes.
Segments gridSegments() {
  Segments s;
  s.width = 320;
  s.height = 240;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) {
      cv::Mat m(240, 320, CV_8UC1, cv::Scalar(0));
      m(cv::Rect(c * 64, r * 60, 64, 60)).setTo(255);
      s.items.push_back(segmentFromMask(m));
    }
  return s;
}

void BM_ClipPreprocess20Crops(benchmark::State& state) {
  const Observation obs = randomFrame();
  const Segments segs = gridSegments();
  for (auto _ : state) {
    std::vector<cv::Mat> crops;
    for (const auto& s : segs.items) crops.push_back(clipCrop(obs.rgb, s.bbox));
    benchmark::DoNotOptimize(
        normalizedBlob(crops, {0.48145466f, 0.4578275f, 0.40821073f}, {0.26862954f, 0.26130258f, 0.27577711f}));
  }
}
BENCHMARK(BM_ClipPreprocess20Crops)->Unit(benchmark::kMillisecond);

void BM_ClipFrame20Segments(benchmark::State& state) {
  ClipConfig config;
  config.model = (models() / "clip_image.onnx").string();
  config.text_embeddings = (models() / "clip_text.npy").string();
  config.labels = {"floor", "rug"};
  config.batch_size = static_cast<int>(state.range(0));
  const auto trav = makeClipTraversability(config);
  const Observation obs = randomFrame();
  const Segments segs = gridSegments();
  for (auto _ : state) benchmark::DoNotOptimize(trav->traversable(obs, segs, {}));
}
BENCHMARK(BM_ClipFrame20Segments)->Arg(1)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_SuperPointPostprocess(benchmark::State& state) {
  // Reference size: 240x320 resized to 768x1024 -> 96x128 cells, top 2048 keypoints.
  cv::RNG rng(5);
  cv::Mat scores({1, 65, 96, 128}, CV_32F), desc({1, 256, 96, 128}, CV_32F);
  rng.fill(scores, cv::RNG::NORMAL, 0, 2);
  rng.fill(desc, cv::RNG::NORMAL, 0, 1);
  const SuperPointConfig c;
  for (auto _ : state) {
    const cv::Mat heat = simpleNms(superPointHeatmap(scores, false), c.nms_radius);
    const Keypoints k = selectKeypoints(heat, c.detection_threshold, c.remove_borders, c.max_keypoints);
    benchmark::DoNotOptimize(sampleDescriptors(desc, k.points));
  }
}
BENCHMARK(BM_SuperPointPostprocess)->Unit(benchmark::kMillisecond);

cv::Mat unitRows(int n, std::uint64_t seed) {
  cv::Mat d(n, 256, CV_32F);
  cv::RNG(seed).fill(d, cv::RNG::NORMAL, 0, 1);
  for (int r = 0; r < n; ++r) d.row(r) /= cv::norm(d.row(r));
  return d;
}

void BM_MutualNearestMatches2048(benchmark::State& state) {
  const cv::Mat a = unitRows(2048, 1), b = unitRows(2048, 2);
  for (auto _ : state) benchmark::DoNotOptimize(mutualNearestMatches(a, b, 0.7));
}
BENCHMARK(BM_MutualNearestMatches2048)->Unit(benchmark::kMillisecond);

void BM_LightGlueFilter2048(benchmark::State& state) {
  cv::Mat s(2048, 2048, CV_32F);
  cv::RNG(9).fill(s, cv::RNG::NORMAL, -5, 2);
  for (auto _ : state) benchmark::DoNotOptimize(filterMatchScores(s, 0.1));
}
BENCHMARK(BM_LightGlueFilter2048)->Unit(benchmark::kMillisecond);

void BM_SuperPointLightGlueExtractAndMatch(benchmark::State& state) {
  SuperPointConfig sp;
  sp.model = (models() / "superpoint.onnx").string();
  LightGlueConfig lg;
  lg.model = (models() / "lightglue.onnx").string();
  const auto m = makeSuperPointLightGlue(sp, lg, {320, 240});
  const Observation obs = randomFrame();
  const Segments segs = gridSegments();
  for (auto _ : state) {
    const auto f = m->extract(obs, segs);
    benchmark::DoNotOptimize(m->match(*f, segs, *f, segs, false));
  }
}
BENCHMARK(BM_SuperPointLightGlueExtractAndMatch)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tango::perception

BENCHMARK_MAIN();
