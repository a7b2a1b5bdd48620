#include "perception/dnn/dnn_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::perception {

const EnumNames<DepthOutput>& enumNames(DepthOutput) {
  static const EnumNames<DepthOutput> k("depth output", {{DepthOutput::kMetric, "metric"}, {DepthOutput::kInverse, "inverse"}});
  return k;
}

const EnumNames<DepthResize>& enumNames(DepthResize) {
  static const EnumNames<DepthResize> k("depth resize",
                                        {{DepthResize::kNearest, "nearest"}, {DepthResize::kBilinear, "bilinear"}});
  return k;
}

namespace {

void requireUnit(double x, const std::string& key) {
  require(std::isfinite(x) && x >= 0.0 && x <= 1.0, "{} = {}: expected in [0, 1]", key, x);
}

void requirePath(const std::string& path, const std::string& key) {
  require(!path.empty(), "{} is empty: expected the path of the ONNX export (docs/models.md)", key);
}

}  // namespace

void FastSamConfig::validate(const ConfigKey& key) const {
  requirePath(model, key("model"));
  require(imgsz >= 32 && imgsz <= 4096 && imgsz % 32 == 0, "{} = {}: expected a multiple of 32 in [32, 4096]",
          key("imgsz"), imgsz);
  requireUnit(confidence, key("confidence"));
  requireUnit(iou, key("iou"));
  requireUnit(mask_threshold, key("mask_threshold"));
  require(max_detections >= 1, "{} = {}: expected >= 1", key("max_detections"), max_detections);
}

void DepthAnythingConfig::validate(const ConfigKey& key) const {
  requirePath(model, key("model"));
  require(input_height >= 14 && input_height % 14 == 0 && input_width >= 14 && input_width % 14 == 0,
          "{} x {} = {} x {}: expected multiples of 14", key("input_height"), key("input_width"), input_height,
          input_width);
  require(std::isfinite(metric_scale) && metric_scale > 0, "{} = {}: expected > 0", key("metric_scale"), metric_scale);
  require(std::isfinite(inverse_scale) && inverse_scale != 0, "{} = {}: expected finite and nonzero",
          key("inverse_scale"), inverse_scale);
  require(std::isfinite(inverse_shift), "{} = {}: expected finite", key("inverse_shift"), inverse_shift);
}

void ClipConfig::validate(const ConfigKey& key) const {
  requirePath(model, key("model"));
  require(!input.empty() && !output.empty(), "{} / {}: expected tensor names", key("input"), key("output"));
  require(!text_embeddings.empty(), "{} is empty: expected an .npy [L, D] file", key("text_embeddings"));
  require(!labels.empty(), "{} is empty: expected the traversable labels", key("labels"));
  require(std::isfinite(threshold) && threshold >= -1 && threshold <= 1,
          "{} = {}: expected a cosine similarity in [-1, 1]", key("threshold"), threshold);
  require(min_area_px >= 0, "{} = {}: expected >= 0", key("min_area_px"), min_area_px);
  require(batch_size >= 1 && batch_size <= 256, "{} = {}: expected in [1, 256]", key("batch_size"), batch_size);
}

void SuperPointConfig::validate(const ConfigKey& key) const {
  requirePath(model, key("model"));
  require(resize_long_side == 0 || (resize_long_side >= 16 && resize_long_side <= 8192),
          "{} = {}: expected 0 or in [16, 8192]", key("resize_long_side"), resize_long_side);
  require(nms_radius >= 0 && nms_radius <= 32, "{} = {}: expected in [0, 32]", key("nms_radius"), nms_radius);
  requireUnit(detection_threshold, key("detection_threshold"));
  require(remove_borders >= 0, "{} = {}: expected >= 0", key("remove_borders"), remove_borders);
  require(max_keypoints >= 1, "{} = {}: expected >= 1", key("max_keypoints"), max_keypoints);
}

void LightGlueConfig::validate(const ConfigKey& key) const {
  require(num_keypoints >= 0, "{} = {}: expected >= 0", key("num_keypoints"), num_keypoints);
  requireUnit(filter_threshold, key("filter_threshold"));
  require(std::isfinite(mnn_min_similarity) && mnn_min_similarity >= -1 && mnn_min_similarity <= 1,
          "{} = {}: expected in [-1, 1]", key("mnn_min_similarity"), mnn_min_similarity);
}

void GlobalDescriptorConfig::validate(const ConfigKey& key) const {
  requirePath(model, key("model"));
  require(!input.empty() && !output.empty(), "{} / {}: expected tensor names", key("input"), key("output"));
  require(input_width >= 8 && input_width <= 4096 && input_height >= 8 && input_height <= 4096,
          "{} x {} = {} x {}: expected sides in [8, 4096]", key("input_width"), key("input_height"), input_width,
          input_height);
}

void DnnConfig::validate(const ConfigKey& key) const {
  fastsam.validate(key / "fastsam");
  depth_anything.validate(key / "depth_anything");
  clip.validate(key / "clip");
  superpoint.validate(key / "superpoint");
  lightglue.validate(key / "lightglue");
  global_descriptor.validate(key / "global_descriptor");
}

}  // namespace tango::perception
