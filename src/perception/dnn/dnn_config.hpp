#pragma once
// Settings of the foundation-model back-ends run through OpenCV DNN (ONNX exports the
// user brings; docs/models.md says how to export each and what signature it must have).
// Defaults reproduce the reference's settings (docs/reference.md §4–§6) except where noted.
// Relative model paths are resolved against the working directory.
#include <string>
#include <vector>

#include "core/config_key.hpp"
#include "core/enum_names.hpp"

namespace tango::perception {

// What a depth network outputs.
enum class DepthOutput {
  kMetric,   // metres = metric_scale * out
  kInverse,  // affine-invariant inverse depth: metres = 1 / (inverse_scale * out + inverse_shift)
};
// How the depth map is resized back to the image.
enum class DepthResize { kNearest, kBilinear };  // nearest: the reference's
const EnumNames<DepthOutput>& enumNames(DepthOutput);
const EnumNames<DepthResize>& enumNames(DepthResize);

// FastSAM / YOLOv8-seg export: images [1,3,H,W] -> output0 [1,4+nc+32,A], output1 [1,32,H/4,W/4].
struct FastSamConfig {
  std::string model = "models/fastsam_s.onnx";  // ONNX export (opset 12, constant-folded)
  int imgsz = 480;                 // long side of the letterboxed net input (reference max(H, W, 480))
  bool square = false;             // pad to imgsz x imgsz; false = ultralytics "auto" (pad to a multiple of 32)
  double confidence = 0.5;         // a detection needs a best class score above this
  double iou = 0.7;                // NMS IoU above which the weaker box is dropped
  int max_detections = 300;        // kept after NMS, best first
  double mask_threshold = 0.5;     // sigmoid(coefficients . prototypes) above this is inside
  bool swap_rb = false;            // reference quirk (docs/reference.md §4.2 step 1): feed the net B,G,R planes
  bool reference_padding = false;  // reference quirk (docs/reference.md §4.2 step 7): resize masks with the padding kept
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "FastSAM / YOLOv8-seg ONNX export");
    v("imgsz", imgsz, "long side of the letterboxed net input, pixels (multiple of 32)");
    v("square", square, "letterbox to imgsz x imgsz instead of the minimal multiple of 32");
    v("confidence", confidence, "minimum detection score");
    v("iou", iou, "NMS IoU threshold");
    v("max_detections", max_detections, "detections kept after NMS");
    v("mask_threshold", mask_threshold, "mask probability threshold");
    v("swap_rb", swap_rb, "reference quirk: feed R/B-swapped colours");
    v("reference_padding", reference_padding, "reference quirk: masks squashed by the letterbox padding");
  }
};

// Depth Anything export: image [1,3,H,W] (H, W multiples of 14) -> depth [1,H',W'].
struct DepthAnythingConfig {
  std::string model = "models/depth_anything_metric_indoor.onnx";  // ONNX export
  int input_height = 392;          // net input height (multiple of 14); the reference's size for 240x320
  int input_width = 518;           // net input width (multiple of 14)
  bool keep_aspect = true;         // fit the image into input_* with MiDaS "minimal" keep-aspect resizing
  DepthOutput output = DepthOutput::kMetric;
  double metric_scale = 0.44;      // reference's empirical depth_scale (docs/reference.md §5)
  double inverse_scale = 1.0;      // a: disparity = a * out + b (inverse output only)
  double inverse_shift = 0.0;      // b
  DepthResize resize = DepthResize::kNearest;  // back to the image size
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "Depth Anything ONNX export");
    v("input_height", input_height, "net input height, multiple of 14");
    v("input_width", input_width, "net input width, multiple of 14");
    v("keep_aspect", keep_aspect, "keep the image's aspect ratio (MiDaS 'minimal' resize)");
    v("output", output, "what the net outputs: metric depth or affine-invariant inverse depth");
    v("metric_scale", metric_scale, "metres per metric output unit");
    v("inverse_scale", inverse_scale, "inverse output: disparity = inverse_scale * out + inverse_shift");
    v("inverse_shift", inverse_shift, "inverse output: disparity offset");
    v("resize", resize, "interpolation back to the image size");
  }
};

// CLIP image tower: image [B,3,224,224] -> embedding [B,D], against precomputed text embeddings.
struct ClipConfig {
  std::string model = "models/clip_vitb32_image.onnx";  // image tower export
  std::string input = "image";                          // input name of the export
  std::string output = "embedding";                     // output name of the export
  // .npy float32/float64 [L, D]: row l = the CLIP text embedding of labels[l] (any norm).
  std::string text_embeddings = "models/clip_vitb32_traversable.npy";
  std::vector<std::string> labels{"floor",  "flooring", "floor mat", "floor vent", "carpet",   "mat",
                                  "rug",    "doormat",  "shower floor", "pavement", "ground", "tiles"};
  double threshold = 0.25;         // min cosine similarity of a segment to its best label (uncalibrated)
  bool reference_argmax = false;   // reference (docs/reference.md §4.2 step 3): each label marks its best segment, no threshold
  int min_area_px = 100;           // segments with area <= this are not classified (reference: 100)
  int batch_size = 1;              // crops per forward (1 for fixed-batch exports)
  bool swap_rb = false;            // reference quirk: crops with R/B swapped
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "CLIP image encoder ONNX export");
    v("input", input, "input tensor name");
    v("output", output, "output tensor name");
    v("text_embeddings", text_embeddings, ".npy [L, D] text embeddings, one row per label");
    v("labels", labels, "traversable labels, in the order of the text embedding rows");
    v("threshold", threshold, "min cosine similarity for a traversable segment");
    v("reference_argmax", reference_argmax, "reference: every label marks its best segment");
    v("min_area_px", min_area_px, "segments this small or smaller are skipped");
    v("batch_size", batch_size, "crops per forward");
    v("swap_rb", swap_rb, "reference quirk: R/B-swapped crops");
  }
};

// SuperPoint dense-head export: image [1,1,H,W] -> scores [1,65,H/8,W/8], descriptors [1,256,H/8,W/8].
struct SuperPointConfig {
  std::string model = "models/superpoint.onnx";
  int resize_long_side = 1024;      // net input long side (reference 1024); 0 = image size
  bool scores_softmaxed = false;    // the export already applies the 65-way softmax
  int nms_radius = 4;               // keypoint non-maximum suppression radius, net pixels
  double detection_threshold = 0.0; // keypoint score above this (reference 0: top-k decides)
  int remove_borders = 4;           // keypoints this close to the net-input border are dropped
  int max_keypoints = 2048;         // best-scoring keypoints kept
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "SuperPoint dense-head ONNX export");
    v("resize_long_side", resize_long_side, "net input long side, pixels (0 = image size)");
    v("scores_softmaxed", scores_softmaxed, "scores output is already softmaxed");
    v("nms_radius", nms_radius, "keypoint NMS radius, net pixels");
    v("detection_threshold", detection_threshold, "minimum keypoint score");
    v("remove_borders", remove_borders, "border margin without keypoints, net pixels");
    v("max_keypoints", max_keypoints, "keypoints kept per image");
  }
};

// LightGlue matcher export: kpts0 [1,N,2], kpts1 [1,M,2] (normalised), desc0 [1,N,256],
// desc1 [1,M,256] -> scores [1,N+1,M+1] or [1,N,M] (log assignment).
struct LightGlueConfig {
  std::string model = "models/lightglue_superpoint.onnx";  // "" = mutual nearest neighbours instead
  int num_keypoints = 0;           // fixed N = M of the export (pad/truncate); 0 = any
  double filter_threshold = 0.1;   // min match probability (LightGlue default)
  double mnn_min_similarity = 0.7; // descriptor cosine for the mutual-nearest-neighbour fallback
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "LightGlue ONNX export; empty = mutual nearest neighbours");
    v("num_keypoints", num_keypoints, "fixed keypoint count of the export, 0 = dynamic");
    v("filter_threshold", filter_threshold, "minimum match probability");
    v("mnn_min_similarity", mnn_min_similarity, "fallback matcher: minimum descriptor cosine");
  }
};

// Global image descriptor export (NetVLAD / CosPlace style, place recognition):
// <input> [1,3,H,W] (ImageNet mean/std) -> <output> [1,D]; tango L2-normalises the vector.
struct GlobalDescriptorConfig {
  std::string model = "models/global_descriptor.onnx";  // ONNX export
  std::string input = "image";       // input tensor name of the export
  std::string output = "descriptor";  // output tensor name of the export
  int input_width = 320;             // the frame is resized (bilinear) to input_width x input_height
  int input_height = 240;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("model", model, "global image descriptor ONNX export (NetVLAD / CosPlace style)");
    v("input", input, "input tensor name");
    v("output", output, "output tensor name");
    v("input_width", input_width, "net input width, pixels");
    v("input_height", input_height, "net input height, pixels");
  }
};

struct DnnConfig {
  FastSamConfig fastsam;
  DepthAnythingConfig depth_anything;
  ClipConfig clip;
  SuperPointConfig superpoint;
  LightGlueConfig lightglue;
  GlobalDescriptorConfig global_descriptor;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("fastsam", fastsam, "FastSAM segmenter");
    v("depth_anything", depth_anything, "Depth Anything depth");
    v("clip", clip, "CLIP traversability");
    v("superpoint", superpoint, "SuperPoint keypoints");
    v("lightglue", lightglue, "LightGlue matcher");
    v("global_descriptor", global_descriptor, "global image descriptor for place recognition");
  }
};

}  // namespace tango::perception
