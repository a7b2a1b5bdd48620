#include "perception/dnn/dnn_config.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::perception {
namespace {

void requireUnit(double x, const char* key) {
  require(std::isfinite(x) && x >= 0.0 && x <= 1.0, "perception.dnn.{} = {}: expected in [0, 1]", key, x);
}

void requirePath(const std::string& path, const char* key) {
  require(!path.empty(), "perception.dnn.{} is empty: expected the path of the ONNX export (docs/models.md)", key);
}

}  // namespace

void FastSamConfig::validate() const {
  requirePath(model, "fastsam.model");
  require(imgsz >= 32 && imgsz <= 4096 && imgsz % 32 == 0,
          "perception.dnn.fastsam.imgsz = {}: expected a multiple of 32 in [32, 4096]", imgsz);
  requireUnit(confidence, "fastsam.confidence");
  requireUnit(iou, "fastsam.iou");
  requireUnit(mask_threshold, "fastsam.mask_threshold");
  require(max_detections >= 1, "perception.dnn.fastsam.max_detections = {}: expected >= 1", max_detections);
}

void DepthAnythingConfig::validate() const {
  requirePath(model, "depth_anything.model");
  require(input_height >= 14 && input_height % 14 == 0 && input_width >= 14 && input_width % 14 == 0,
          "perception.dnn.depth_anything.input_height x input_width = {} x {}: expected multiples of 14",
          input_height, input_width);
  requireOneOf("perception.dnn.depth_anything.output", output, {"metric", "inverse"});
  require(std::isfinite(metric_scale) && metric_scale > 0,
          "perception.dnn.depth_anything.metric_scale = {}: expected > 0", metric_scale);
  require(std::isfinite(inverse_scale) && inverse_scale != 0,
          "perception.dnn.depth_anything.inverse_scale = {}: expected finite and nonzero", inverse_scale);
  require(std::isfinite(inverse_shift), "perception.dnn.depth_anything.inverse_shift = {}: expected finite",
          inverse_shift);
  requireOneOf("perception.dnn.depth_anything.resize", resize, {"nearest", "bilinear"});
}

void ClipConfig::validate() const {
  requirePath(model, "clip.model");
  require(!input.empty() && !output.empty(), "perception.dnn.clip.input/output: expected tensor names");
  require(!text_embeddings.empty(), "perception.dnn.clip.text_embeddings is empty: expected an .npy [L, D] file");
  require(!labels.empty(), "perception.dnn.clip.labels is empty: expected the traversable labels");
  require(std::isfinite(threshold) && threshold >= -1 && threshold <= 1,
          "perception.dnn.clip.threshold = {}: expected a cosine similarity in [-1, 1]", threshold);
  require(min_area_px >= 0, "perception.dnn.clip.min_area_px = {}: expected >= 0", min_area_px);
  require(batch_size >= 1 && batch_size <= 256, "perception.dnn.clip.batch_size = {}: expected in [1, 256]",
          batch_size);
}

void SuperPointConfig::validate() const {
  requirePath(model, "superpoint.model");
  require(resize_long_side == 0 || (resize_long_side >= 16 && resize_long_side <= 8192),
          "perception.dnn.superpoint.resize_long_side = {}: expected 0 or in [16, 8192]", resize_long_side);
  require(nms_radius >= 0 && nms_radius <= 32, "perception.dnn.superpoint.nms_radius = {}: expected in [0, 32]",
          nms_radius);
  requireUnit(detection_threshold, "superpoint.detection_threshold");
  require(remove_borders >= 0, "perception.dnn.superpoint.remove_borders = {}: expected >= 0", remove_borders);
  require(max_keypoints >= 1, "perception.dnn.superpoint.max_keypoints = {}: expected >= 1", max_keypoints);
}

void LightGlueConfig::validate() const {
  require(num_keypoints >= 0, "perception.dnn.lightglue.num_keypoints = {}: expected >= 0", num_keypoints);
  requireUnit(filter_threshold, "lightglue.filter_threshold");
  require(std::isfinite(mnn_min_similarity) && mnn_min_similarity >= -1 && mnn_min_similarity <= 1,
          "perception.dnn.lightglue.mnn_min_similarity = {}: expected in [-1, 1]", mnn_min_similarity);
}

void GlobalDescriptorConfig::validate() const {
  requirePath(model, "global_descriptor.model");
  require(!input.empty() && !output.empty(), "perception.dnn.global_descriptor.input/output: expected tensor names");
  require(input_width >= 8 && input_width <= 4096 && input_height >= 8 && input_height <= 4096,
          "perception.dnn.global_descriptor input {}x{}: expected sides in [8, 4096]", input_width, input_height);
}

void DnnConfig::validate() const {
  fastsam.validate();
  depth_anything.validate();
  clip.validate();
  superpoint.validate();
  lightglue.validate();
  global_descriptor.validate();
}

}  // namespace tango::perception
