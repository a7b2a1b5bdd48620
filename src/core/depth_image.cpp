#include "core/depth_image.hpp"

#include <cfloat>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/image_type.hpp"
#include "core/npy.hpp"

namespace tango {
namespace {

// Non-finite → 0 (no reading); negative finite → tango::Error naming the pixel.
template <class T>
cv::Mat metresWithoutGaps(const cv::Mat& depth, const char* what) {
  cv::Mat out(depth.size(), CV_32FC1);
  for (int r = 0; r < depth.rows; ++r) {
    const T* in = depth.ptr<T>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const T d = in[c];
      if (!std::isfinite(d)) {
        o[c] = 0.f;
        continue;
      }
      require(d >= 0, "{}: depth {} m at row {}, col {}: expected >= 0 metres (NaN, inf or 0 for no reading)",
              what, static_cast<double>(d), r, c);
      o[c] = static_cast<float>(d);
    }
  }
  return out;
}

}  // namespace

cv::Mat depthMetres(const cv::Mat& depth, const char* what) {
  if (depth.empty()) return depth;
  require(depth.channels() == 1 && depth.dims == 2,
          "{}: depth is {}: expected one channel of float32 / float64 metres or uint16 millimetres", what,
          describeImage(depth));
  switch (depth.depth()) {
    case CV_32F:
      // The common case (a simulator, a driver that already filled its holes) costs one scan.
      if (cv::checkRange(depth, true, nullptr, 0.0, DBL_MAX)) return depth;
      return metresWithoutGaps<float>(depth, what);
    case CV_64F: return metresWithoutGaps<double>(depth, what);
    case CV_16U: {
      cv::Mat out;
      depth.convertTo(out, CV_32F, 0.001);  // millimetres; 0 stays 0 (no reading)
      return out;
    }
    default:
      fail("{}: depth is {}: expected float32 / float64 metres or uint16 millimetres", what, describeImage(depth));
  }
}

cv::Mat readDepthFile(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  const cv::Mat raw = (ext == ".npy" || ext == ".NPY") ? readNpy(path) : readImage(path);
  const std::string what = "'" + path.string() + "'";
  require(raw.channels() == 1, "{}: depth is {}: expected one channel", what, describeImage(raw));
  return depthMetres(raw, what.c_str());
}

}  // namespace tango
