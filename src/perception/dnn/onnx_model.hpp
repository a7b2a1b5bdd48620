#pragma once
// An ONNX net loaded through OpenCV DNN, with the input and output tensor names a
// back-end relies on checked at load time. cv::dnn::Net stays out of this header.
#include <array>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace tango::perception {

class OnnxModel {
 public:
  // Loads `path`; `what` names the back-end in messages ("FastSAM"). tango::Error naming
  // the file if it is missing, is not an ONNX model OpenCV 4.6 can parse, or lacks one of
  // the inputs or outputs.
  OnnxModel(const std::string& path, const std::string& what, std::vector<std::string> inputs,
            std::vector<std::string> outputs);
  ~OnnxModel();
  OnnxModel(OnnxModel&&) noexcept;
  OnnxModel& operator=(OnnxModel&&) noexcept;

  // One blob per input (in constructor order) -> one blob per output. Serialised (a
  // cv::dnn::Net is not re-entrant). tango::Error naming the file and the input shapes
  // if OpenCV rejects the inputs.
  std::vector<cv::Mat> run(const std::vector<cv::Mat>& inputs) const;

  const std::string& path() const;
  // "FastSAM model 'path'", the prefix of every message about this model.
  std::string describe() const;
  // tango::Error "<describe()>: output 'name' has shape [..]: expected [..]" unless the
  // blob of output `index` has `expected` (-1 = any size in that dimension).
  void requireShape(std::size_t index, const cv::Mat& blob, const std::vector<int>& expected) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::vector<int> blobShape(const cv::Mat& blob);
std::string shapeString(const std::vector<int>& shape);

// The ImageNet normalisation most image backbones are trained with (normalizedBlob).
inline constexpr std::array<float, 3> kImageNetMean{0.485f, 0.456f, 0.406f};
inline constexpr std::array<float, 3> kImageNetStd{0.229f, 0.224f, 0.225f};

// NCHW float blob of RGB CV_8UC3 images of one size: plane c = (x / 255 - mean[c]) / std[c];
// with swap_rb the planes are filled from B, G, R (the reference's channel quirk).
cv::Mat normalizedBlob(const std::vector<cv::Mat>& rgb_images, const std::array<float, 3>& mean,
                       const std::array<float, 3>& std, bool swap_rb = false);

// A 2-D CV_32F view (rows x cols) of plane `index` of a [.., rows, cols] blob (no copy).
cv::Mat blobPlane(const cv::Mat& blob, int index);

}  // namespace tango::perception
