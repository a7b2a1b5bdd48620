#include "perception/dnn/depth_anything.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

class DepthAnything final : public DepthSource {
 public:
  DepthAnything(const DepthAnythingConfig& config, cv::Size image_size)
      : config_(config), model_(config.model, "Depth Anything", {"image"}, {"depth"}) {
    Observation warm_up;
    warm_up.rgb = cv::Mat(image_size, CV_8UC3, cv::Scalar::all(0));
    depth(warm_up);
  }

  cv::Mat depth(const Observation& obs) const override {
    validateObservation(obs, "Depth Anything");
    const cv::Size target(config_.input_width, config_.input_height);
    const cv::Size input = config_.keep_aspect ? keepAspectInputSize(obs.rgb.size(), target, 14) : target;
    const cv::Mat blob = normalizedBlob({resizeAlignCorners(obs.rgb, input)}, kImageNetMean, kImageNetStd);
    const cv::Mat out = model_.run({blob})[0];
    // [1,H',W'] as exported, [1,1,H',W'] from some exporters.
    const bool ok = (out.dims == 3 && out.size[0] == 1) || (out.dims == 4 && out.size[0] == 1 && out.size[1] == 1);
    if (!ok) model_.requireShape(0, out, {1, -1, -1});
    return depthFromOutput(blobPlane(out, 0), obs.rgb.size(), config_);
  }

 private:
  DepthAnythingConfig config_;
  OnnxModel model_;
};

int nearestMultiple(double x, int multiple) {
  // np.round (half to even) as MiDaS; never below one multiple.
  const int y = static_cast<int>(std::nearbyint(x / multiple)) * multiple;
  return std::max(y, multiple);
}

}  // namespace

cv::Size keepAspectInputSize(cv::Size image, cv::Size target, int multiple) {
  require(image.width > 0 && image.height > 0 && target.width > 0 && target.height > 0 && multiple > 0,
          "keepAspectInputSize: sizes must be positive");
  double sh = static_cast<double>(target.height) / image.height, sw = static_cast<double>(target.width) / image.width;
  if (std::abs(1 - sw) < std::abs(1 - sh))
    sh = sw;
  else
    sw = sh;
  return {nearestMultiple(sw * image.width, multiple), nearestMultiple(sh * image.height, multiple)};
}

cv::Mat resizeAlignCorners(const cv::Mat& src, cv::Size size) {
  require(!src.empty() && size.width > 0 && size.height > 0, "resizeAlignCorners: empty input or size");
  if (src.size() == size) return src.clone();
  const double sx = size.width > 1 ? (src.cols - 1.0) / (size.width - 1.0) : 0.0;
  const double sy = size.height > 1 ? (src.rows - 1.0) / (size.height - 1.0) : 0.0;
  const cv::Matx23d src_from_dst(sx, 0, 0, 0, sy, 0);
  cv::Mat dst;
  cv::warpAffine(src, dst, src_from_dst, size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return dst;
}

cv::Mat depthFromOutput(const cv::Mat& output, cv::Size image, const DepthAnythingConfig& config) {
  require(output.type() == CV_32FC1 && !output.empty(), "Depth Anything output: expected a CV_32FC1 plane");
  cv::Mat resized;
  cv::resize(output, resized, image, 0, 0, config.resize == DepthResize::kBilinear ? cv::INTER_LINEAR : cv::INTER_NEAREST);
  const bool metric = config.output == DepthOutput::kMetric;
  for (int r = 0; r < resized.rows; ++r) {
    float* p = resized.ptr<float>(r);
    for (int c = 0; c < resized.cols; ++c) {
      const double v = p[c];
      double d = metric ? config.metric_scale * v : 1.0 / (config.inverse_scale * v + config.inverse_shift);
      if (!metric && !(config.inverse_scale * v + config.inverse_shift > 0)) d = 0;
      p[c] = (std::isfinite(d) && d > 0) ? static_cast<float>(d) : 0.f;
    }
  }
  return resized;
}

std::unique_ptr<DepthSource> makeDepthAnything(const DepthAnythingConfig& config, cv::Size image_size) {
  config.validate();
  return std::make_unique<DepthAnything>(config, image_size);
}

}  // namespace tango::perception
