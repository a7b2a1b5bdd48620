#include "perception/dnn/global_descriptor.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

class OnnxGlobalDescriber final : public PlaceDescriber {
 public:
  explicit OnnxGlobalDescriber(const GlobalDescriptorConfig& config)
      : config_(config), model_(config.model, "global descriptor", {config.input}, {config.output}) {
    Observation warm_up;
    warm_up.rgb = cv::Mat(config.input_height, config.input_width, CV_8UC3, cv::Scalar::all(0));
    describe(warm_up, FrameFeatures{});
  }

  std::vector<float> describe(const Observation& obs, const FrameFeatures&) const override {
    validateObservation(obs, "global descriptor");
    const cv::Size input(config_.input_width, config_.input_height);
    cv::Mat resized = obs.rgb;
    if (obs.rgb.size() != input) cv::resize(obs.rgb, resized, input, 0, 0, cv::INTER_LINEAR);
    const cv::Mat out = model_.run({normalizedBlob({resized}, kImageNetMean, kImageNetStd)})[0];
    try {
      return unitGlobalDescriptor(out);
    } catch (const Error& e) {
      fail("{}: {}", model_.describe(), e.what());
    }
  }

 private:
  GlobalDescriptorConfig config_;
  OnnxModel model_;
};

}  // namespace

std::vector<float> unitGlobalDescriptor(const cv::Mat& output) {
  const std::vector<int> shape = blobShape(output);
  const bool ok = output.type() == CV_32F && ((shape.size() == 2 && shape[0] == 1) ||
                                              (shape.size() == 4 && shape[0] == 1 && shape[2] == 1 && shape[3] == 1));
  require(ok && shape[1] >= 1, "global descriptor: output of shape {}: expected float [1,D] or [1,D,1,1]",
          shapeString(shape));
  const float* p = output.ptr<float>();
  std::vector<float> v(p, p + shape[1]);
  double n = 0;
  for (float x : v) {
    require(std::isfinite(x), "global descriptor: output has a non-finite value");
    n += static_cast<double>(x) * x;
  }
  if (n > 0) {
    const float inv = static_cast<float>(1.0 / std::sqrt(n));
    for (float& x : v) x *= inv;
  }
  return v;
}

std::unique_ptr<PlaceDescriber> makeOnnxGlobalDescriber(const GlobalDescriptorConfig& config) {
  config.validate();
  return std::make_unique<OnnxGlobalDescriber>(config);
}

}  // namespace tango::perception
