#pragma once
// Predicted depth from a Depth Anything ONNX export (docs/models.md):
//   image [1,3,H,W]  RGB / 255, ImageNet mean/std, H, W multiples of 14
//   depth [1,H',W']  metric depth, or affine-invariant inverse depth (relative models)
// Pre-processing as the reference (docs/reference.md §5): keep-aspect "minimal" resize to multiples
// of 14 (240x320 -> 392x518), bilinear with align_corners = True. Post: nearest (or
// bilinear) resize to the image, metres = metric_scale * out (0.44 in the reference), or
// 1 / (inverse_scale * out + inverse_shift) for inverse-depth exports; non-positive or
// non-finite values become 0 (unknown).
#include <memory>
#include <opencv2/core/mat.hpp>

#include "perception/depth_source.hpp"
#include "perception/dnn/dnn_config.hpp"

namespace tango::perception {

// MiDaS Resize(keep_aspect_ratio, ensure_multiple_of, resize_method = "minimal"): the
// scale closest to 1 of the two that reach target, sides rounded to multiples.
cv::Size keepAspectInputSize(cv::Size image, cv::Size target, int multiple);
// Bilinear resize with align_corners = True (corner pixel centres map onto each other).
cv::Mat resizeAlignCorners(const cv::Mat& src, cv::Size size);
// Net output plane (CV_32FC1) -> metres at `image` size, per the config.
cv::Mat depthFromOutput(const cv::Mat& output, cv::Size image, const DepthAnythingConfig& config);

// Loads and checks the export, runs a warm-up frame of `image_size` (checks the output
// shape). tango::Error naming the file on any mismatch.
std::unique_ptr<DepthSource> makeDepthAnything(const DepthAnythingConfig& config, cv::Size image_size);

}  // namespace tango::perception
