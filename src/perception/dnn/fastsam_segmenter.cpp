#include "perception/dnn/fastsam_segmenter.hpp"

#include <cmath>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

constexpr int kStride = 32;   // YOLOv8's largest stride: input sizes are multiples of it
constexpr int kNumMasks = 32; // YOLOv8-seg prototypes
// ultralytics offsets boxes by class * 7680 so that one NMS keeps classes apart.
constexpr float kClassOffset = 7680.f;

// Anchors of a YOLOv8 head at strides 8, 16, 32.
int anchorCount(cv::Size input) {
  int a = 0;
  for (int s : {8, 16, 32}) a += (input.height / s) * (input.width / s);
  return a;
}

class FastSamSegmenter final : public Segmenter {
 public:
  FastSamSegmenter(const FastSamConfig& config, cv::Size image_size)
      : config_(config), model_(config.model, "FastSAM", {"images"}, {"output0", "output1"}) {
    Observation warm_up;
    warm_up.rgb = cv::Mat(image_size, CV_8UC3, cv::Scalar::all(0));
    segment(warm_up);
  }

  Segments segment(const Observation& obs) const override {
    validateObservation(obs, "FastSAM segmenter");
    const Letterbox box = letterboxGeometry(obs.rgb.size(), config_.imgsz, config_.square);
    const cv::Mat blob = normalizedBlob({letterboxImage(obs.rgb, box)}, {0, 0, 0}, {1, 1, 1}, config_.swap_rb);
    const std::vector<cv::Mat> out = model_.run({blob});
    model_.requireShape(1, out[1], {1, kNumMasks, box.input.height / 4, box.input.width / 4});
    model_.requireShape(0, out[0], {1, -1, anchorCount(box.input)});
    require(out[0].size[1] > 4 + kNumMasks, "{}: output 'output0' has {} rows: expected 4 + classes + {}",
            model_.describe(), out[0].size[1], kNumMasks);
    const auto detections =
        decodeDetections(out[0], kNumMasks, config_.confidence, config_.iou, config_.max_detections);
    return assembleSegments(detections, out[1], box, obs.rgb.size(), config_);
  }

 private:
  FastSamConfig config_;
  OnnxModel model_;
};

}  // namespace

Letterbox letterboxGeometry(cv::Size image, int imgsz, bool square) {
  require(image.width > 0 && image.height > 0 && imgsz > 0, "letterbox: image {}x{}, imgsz {}: expected positive",
          image.width, image.height, imgsz);
  Letterbox b;
  b.scale = std::min(static_cast<double>(imgsz) / image.height, static_cast<double>(imgsz) / image.width);
  b.resized = {static_cast<int>(std::lround(image.width * b.scale)),
               static_cast<int>(std::lround(image.height * b.scale))};
  int dw = imgsz - b.resized.width, dh = imgsz - b.resized.height;
  if (!square) {
    dw %= kStride;
    dh %= kStride;
  }
  // ultralytics: top = round(dh/2 - 0.1), so an odd padding puts the extra row at the bottom.
  b.top = static_cast<int>(std::lround(dh / 2.0 - 0.1));
  b.left = static_cast<int>(std::lround(dw / 2.0 - 0.1));
  b.input = {b.resized.width + dw, b.resized.height + dh};
  return b;
}

cv::Mat letterboxImage(const cv::Mat& rgb, const Letterbox& box) {
  cv::Mat resized;
  if (rgb.size() == box.resized)
    resized = rgb;
  else
    cv::resize(rgb, resized, box.resized, 0, 0, cv::INTER_LINEAR);
  cv::Mat out(box.input, CV_8UC3, cv::Scalar::all(114));
  resized.copyTo(out(cv::Rect(cv::Point(box.left, box.top), box.resized)));
  return out;
}

std::vector<Detection> decodeDetections(const cv::Mat& output0, int num_masks, double confidence, double iou,
                                        int max_detections) {
  require(output0.dims == 3 && output0.size[0] == 1 && output0.size[1] > 4 + num_masks && output0.type() == CV_32F,
          "FastSAM output0 {}: expected [1, 4 + classes + {}, anchors] float", shapeString(blobShape(output0)),
          num_masks);
  const int rows = output0.size[1], anchors = output0.size[2];
  const int classes = rows - 4 - num_masks;
  const cv::Mat table(rows, anchors, CV_32F, const_cast<float*>(output0.ptr<float>()));
  std::vector<cv::Rect2d> shifted;
  std::vector<float> scores;
  std::vector<Detection> candidates;
  for (int a = 0; a < anchors; ++a) {
    int best = 0;
    float score = table.at<float>(4, a);
    for (int c = 1; c < classes; ++c)
      if (table.at<float>(4 + c, a) > score) {
        score = table.at<float>(4 + c, a);
        best = c;
      }
    if (!(score >= confidence)) continue;  // also drops NaN
    const float cx = table.at<float>(0, a), cy = table.at<float>(1, a);
    const float w = table.at<float>(2, a), h = table.at<float>(3, a);
    if (!(std::isfinite(cx) && std::isfinite(cy) && w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h))) continue;
    Detection d;
    d.box = cv::Rect2f(cx - w / 2, cy - h / 2, w, h);
    d.score = score;
    d.class_id = best;
    d.coeffs.resize(num_masks);
    for (int k = 0; k < num_masks; ++k) d.coeffs[k] = table.at<float>(4 + classes + k, a);
    const float offset = best * kClassOffset;
    shifted.emplace_back(d.box.x + offset, d.box.y + offset, d.box.width, d.box.height);
    scores.push_back(score);
    candidates.push_back(std::move(d));
  }
  // top_k = 0: NMSBoxes' top_k caps the candidates before suppression, ultralytics'
  // max_det caps the survivors, so the cap is applied afterwards.
  std::vector<int> keep;
  cv::dnn::NMSBoxes(shifted, scores, static_cast<float>(confidence), static_cast<float>(iou), keep, 1.f, 0);
  std::vector<Detection> out;
  for (int i : keep) {
    if (static_cast<int>(out.size()) >= max_detections) break;
    out.push_back(candidates[i]);
  }
  return out;
}

Segments assembleSegments(const std::vector<Detection>& detections, const cv::Mat& protos, const Letterbox& box,
                          cv::Size image, const FastSamConfig& config) {
  require(protos.dims == 4 && protos.size[0] == 1 && protos.type() == CV_32F,
          "FastSAM output1 {}: expected [1, {}, H/4, W/4] float", shapeString(blobShape(protos)), kNumMasks);
  const int nm = protos.size[1], mh = protos.size[2], mw = protos.size[3];
  const cv::Mat proto_rows(nm, mh * mw, CV_32F, const_cast<float*>(protos.ptr<float>()));
  Segments segs;
  segs.width = image.width;
  segs.height = image.height;
  if (detections.empty()) return segs;
  cv::Mat coeffs(static_cast<int>(detections.size()), nm, CV_32F);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    require(static_cast<int>(detections[i].coeffs.size()) == nm, "FastSAM: detection has {} coefficients, {} protos",
            detections[i].coeffs.size(), nm);
    std::copy(detections[i].coeffs.begin(), detections[i].coeffs.end(), coeffs.ptr<float>(static_cast<int>(i)));
  }
  cv::Mat logits = coeffs * proto_rows;  // detections x (mh * mw)
  const double sx = static_cast<double>(mw) / box.input.width, sy = static_cast<double>(mh) / box.input.height;
  const cv::Rect unpadded(cv::Point(box.left, box.top), box.resized);
  cv::Mat prob(mh, mw, CV_32F), upsampled, at_image, binary;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    // ultralytics crop_mask: keep proto cells whose index lies in [x1, x2) x [y1, y2).
    const cv::Rect2f& b = detections[i].box;
    const double x1 = b.x * sx, x2 = (b.x + b.width) * sx, y1 = b.y * sy, y2 = (b.y + b.height) * sy;
    const float* row_logits = logits.ptr<float>(static_cast<int>(i));
    for (int r = 0; r < mh; ++r) {
      float* p = prob.ptr<float>(r);
      const bool row_in = r >= y1 && r < y2;
      for (int c = 0; c < mw; ++c)
        p[c] = (row_in && c >= x1 && c < x2) ? 1.f / (1.f + std::exp(-row_logits[r * mw + c])) : 0.f;
    }
    cv::resize(prob, upsampled, box.input, 0, 0, cv::INTER_LINEAR);
    if (config.reference_padding) {
      // Quirk: threshold at the input size, then nearest resize of the padded array.
      binary = upsampled > config.mask_threshold;
      cv::resize(binary, binary, image, 0, 0, cv::INTER_NEAREST_EXACT);
    } else {
      cv::resize(upsampled(unpadded), at_image, image, 0, 0, cv::INTER_LINEAR);
      binary = at_image > config.mask_threshold;
    }
    Segment s = segmentFromMask(binary);
    if (s.area > 0) segs.items.push_back(std::move(s));
  }
  sortByAreaDescending(segs);
  return segs;
}

std::unique_ptr<Segmenter> makeFastSamSegmenter(const FastSamConfig& config, cv::Size image_size) {
  config.validate();
  return std::make_unique<FastSamSegmenter>(config, image_size);
}

}  // namespace tango::perception
