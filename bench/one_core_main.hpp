#pragma once
// main() of the benchmarks quoted "on one core": one OpenCV thread, then Google Benchmark.
// Include from exactly one file of a benchmark binary, instead of BENCHMARK_MAIN().
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
