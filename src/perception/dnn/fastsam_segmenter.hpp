#pragma once
// FastSAM (YOLOv8-seg) segmentation from an ultralytics ONNX export (docs/models.md):
//   images  [1,3,H,W]  RGB / 255, letterboxed (pad value 114), H, W multiples of 32
//   output0 [1,4+nc+32,A]  per anchor: box cx, cy, w, h (input pixels), nc class scores, 32 mask coefficients
//   output1 [1,32,H/4,W/4] mask prototypes
// Post-processing (docs/reference.md §4.1–4.2): score > confidence, class-aware NMS, mask =
// sigmoid(coefficients . prototypes) cropped to the box, bilinear upsampling to the net
// input, letterbox removed, > mask_threshold, segments at the image size area-descending.
//
// Difference from the reference (docs/reference.md §18.1): the reference resizes the padded
// mask straight to the image size, squashing every mask vertically by the padding
// (12 rows top and bottom at 240x320); here the padding is cut off first, so masks are
// registered with the RGB image, the keypoints and the depth. `reference_padding`
// restores the quirk. `swap_rb` reproduces the reference's R/B swap (docs/reference.md §18.2).
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/dnn/dnn_config.hpp"
#include "perception/segmenter.hpp"

namespace tango::perception {

// Where the image sits inside the net input (ultralytics LetterBox, centre padding).
struct Letterbox {
  double scale = 1;  // input pixels per image pixel
  cv::Size resized;  // image size after scaling
  int top = 0, left = 0;
  cv::Size input;  // net input size (resized + padding)
};

// ultralytics LetterBox(new_shape = imgsz, auto = !square, stride = 32) geometry.
Letterbox letterboxGeometry(cv::Size image, int imgsz, bool square);
// The letterboxed image (INTER_LINEAR, pad 114), CV_8UC3.
cv::Mat letterboxImage(const cv::Mat& rgb, const Letterbox& box);

struct Detection {
  cv::Rect2f box;            // x1, y1, w, h in net-input pixels
  float score = 0;           // best class score
  int class_id = 0;
  std::vector<float> coeffs; // mask coefficients, one per prototype
};

// Decodes output0 [1, 4+nc+nm, A]: detections with score > confidence, class-aware NMS
// at `iou`, at most `max_detections`, best first.
std::vector<Detection> decodeDetections(const cv::Mat& output0, int num_masks, double confidence, double iou,
                                        int max_detections);

// Masks of the detections at the image size (letterbox removed unless
// config.reference_padding); drops empty masks; area-descending.
Segments assembleSegments(const std::vector<Detection>& detections, const cv::Mat& protos, const Letterbox& box,
                          cv::Size image, const FastSamConfig& config);

// Loads and checks the export and runs one warm-up frame of `image_size` (as the reference
// does), which checks the output shapes. tango::Error naming the file on any mismatch.
std::unique_ptr<Segmenter> makeFastSamSegmenter(const FastSamConfig& config, cv::Size image_size);

}  // namespace tango::perception
