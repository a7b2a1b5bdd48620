#include "perception/dnn/onnx_model.hpp"

#include <filesystem>
#include <mutex>
#include <opencv2/dnn.hpp>

#include "core/error.hpp"

namespace tango::perception {

struct OnnxModel::Impl {
  std::string path, what;
  std::vector<std::string> inputs, outputs;
  mutable cv::dnn::Net net;
  mutable std::mutex mutex;
};

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

// OpenCV messages carry the source location first; keep the part after "error: ".
std::string openCvReason(const cv::Exception& e) { return e.err.empty() ? e.what() : e.err; }

}  // namespace

OnnxModel::OnnxModel(const std::string& path, const std::string& what, std::vector<std::string> inputs,
                     std::vector<std::string> outputs)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->what = what;
  impl_->inputs = std::move(inputs);
  impl_->outputs = std::move(outputs);
  std::error_code ec;
  require(std::filesystem::is_regular_file(path, ec), "{}: no such file (expected the ONNX export, docs/models.md)",
          describe());
  require(std::filesystem::file_size(path, ec) > 0, "{}: file is empty, expected an ONNX model", describe());
  try {
    impl_->net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    fail("{}: not an ONNX model OpenCV {} can parse ({})", describe(), CV_VERSION, openCvReason(e));
  }
  require(!impl_->net.empty(), "{}: OpenCV loaded an empty net", describe());
  std::vector<std::string> have;
  for (const auto& n : impl_->net.getUnconnectedOutLayersNames()) have.push_back(n);
  for (const auto& out : impl_->outputs)
    require(impl_->net.getLayerId(out) >= 0, "{}: has no output '{}' (expected outputs {}; its outputs: {})",
            describe(), out, joined(impl_->outputs), joined(have));
  // setInput only looks the name up, so a placeholder blob checks each input name.
  for (const auto& in : impl_->inputs) {
    try {
      impl_->net.setInput(cv::Mat(1, 1, CV_32F, cv::Scalar(0)), in);
    } catch (const cv::Exception&) {
      fail("{}: has no input '{}' (expected inputs {})", describe(), in, joined(impl_->inputs));
    }
  }
}

OnnxModel::~OnnxModel() = default;
OnnxModel::OnnxModel(OnnxModel&&) noexcept = default;
OnnxModel& OnnxModel::operator=(OnnxModel&&) noexcept = default;

const std::string& OnnxModel::path() const { return impl_->path; }

std::string OnnxModel::describe() const { return fmt::format("{} model '{}'", impl_->what, impl_->path); }

std::vector<cv::Mat> OnnxModel::run(const std::vector<cv::Mat>& inputs) const {
  require(inputs.size() == impl_->inputs.size(), "{}: {} inputs given, expected {}", describe(), inputs.size(),
          impl_->inputs.size());
  std::lock_guard lock(impl_->mutex);
  std::vector<cv::Mat> outs;
  try {
    for (std::size_t i = 0; i < inputs.size(); ++i) impl_->net.setInput(inputs[i], impl_->inputs[i]);
    std::vector<cv::String> names(impl_->outputs.begin(), impl_->outputs.end());
    impl_->net.forward(outs, names);
  } catch (const cv::Exception& e) {
    std::string shapes;
    for (std::size_t i = 0; i < inputs.size(); ++i)
      shapes += fmt::format("{}{} {}", i ? ", " : "", impl_->inputs[i], shapeString(blobShape(inputs[i])));
    fail("{}: forward failed with inputs {} ({}); does the export's input size match the config?", describe(),
         shapes, openCvReason(e));
  }
  // Outputs alias the net's buffers, which the next forward overwrites.
  for (auto& o : outs) o = o.clone();
  return outs;
}

void OnnxModel::requireShape(std::size_t index, const cv::Mat& blob, const std::vector<int>& expected) const {
  const std::vector<int> have = blobShape(blob);
  bool ok = have.size() == expected.size();
  for (std::size_t i = 0; ok && i < have.size(); ++i) ok = expected[i] < 0 || expected[i] == have[i];
  require(ok, "{}: output '{}' has shape {}: expected {}", describe(), impl_->outputs.at(index), shapeString(have),
          shapeString(expected));
}

std::vector<int> blobShape(const cv::Mat& blob) {
  if (blob.empty()) return {};
  return std::vector<int>(blob.size.p, blob.size.p + blob.dims);
}

std::string shapeString(const std::vector<int>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + (shape[i] < 0 ? "?" : std::to_string(shape[i]));
  return s + "]";
}

cv::Mat normalizedBlob(const std::vector<cv::Mat>& rgb_images, const std::array<float, 3>& mean,
                       const std::array<float, 3>& std, bool swap_rb) {
  require(!rgb_images.empty(), "normalizedBlob: no images");
  const cv::Size size = rgb_images[0].size();
  const int n = static_cast<int>(rgb_images.size());
  cv::Mat blob({n, 3, size.height, size.width}, CV_32F);
  std::vector<cv::Mat> planes;
  for (int i = 0; i < n; ++i) {
    const cv::Mat& img = rgb_images[i];
    require(img.type() == CV_8UC3 && img.size() == size, "normalizedBlob: image {} is not CV_8UC3 {}x{}", i,
            size.width, size.height);
    cv::split(img, planes);
    for (int c = 0; c < 3; ++c) {
      const int src = swap_rb ? 2 - c : c;
      cv::Mat dst(size, CV_32F, blob.ptr<float>(i, c));
      const double a = 1.0 / (255.0 * std[c]), b = -mean[c] / std[c];
      planes[src].convertTo(dst, CV_32F, a, b);
    }
  }
  return blob;
}

cv::Mat blobPlane(const cv::Mat& blob, int index) {
  require(blob.dims >= 2 && blob.type() == CV_32F, "blobPlane: expected a float blob of >= 2 dims");
  const int rows = blob.size[blob.dims - 2], cols = blob.size[blob.dims - 1];
  const std::size_t plane = static_cast<std::size_t>(rows) * cols;
  require(index >= 0 && static_cast<std::size_t>(index + 1) * plane <= blob.total(), "blobPlane: plane {} out of range",
          index);
  return cv::Mat(rows, cols, CV_32F, const_cast<float*>(blob.ptr<float>()) + index * plane);
}

}  // namespace tango::perception
