#pragma once
// A parallel loop for the robot-side stages (topomap, perception), which link OpenCV but
// not TBB: cv::parallel_for_ runs on OpenCV's thread pool (TBB in Debian's build) and
// honours cv::setNumThreads. The first exception a body throws is rethrown after the loop.
#include <cstddef>
#include <exception>
#include <mutex>
#include <opencv2/core/utility.hpp>

namespace tango {

template <class F>
void parallelFor(std::size_t n, F&& body) {
  std::exception_ptr first;
  std::mutex mutex;
  cv::parallel_for_(cv::Range(0, static_cast<int>(n)), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      try {
        body(static_cast<std::size_t>(i));
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first) first = std::current_exception();
        return;
      }
    }
  });
  if (first) std::rethrow_exception(first);
}

}  // namespace tango
