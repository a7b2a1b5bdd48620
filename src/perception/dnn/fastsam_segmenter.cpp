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
    if (!(score > confidence)) continue;  // ultralytics keeps scores above conf_thres; drops NaN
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
  const int f = box.input.width / mw;  // input pixels per prototype cell (4)
  require(f >= 1 && box.input.width == f * mw && box.input.height == f * mh,
          "FastSAM output1 {}: expected the net input {}x{} divided by a whole factor", shapeString(blobShape(protos)),
          box.input.width, box.input.height);
  Segments segs;
  segs.width = image.width;
  segs.height = image.height;
  const float* proto = protos.ptr<float>();
  const std::size_t plane = static_cast<std::size_t>(mh) * mw;
  const cv::Rect unpadded(cv::Point(box.left, box.top), box.resized);
  const cv::Rect cells(0, 0, mw, mh);
  for (const Detection& d : detections) {
    require(static_cast<int>(d.coeffs.size()) == nm, "FastSAM: detection has {} coefficients, {} prototypes",
            d.coeffs.size(), nm);
    // ultralytics crop_mask: keep cells whose index lies in [x1, x2) x [y1, y2), box in cells.
    const double x1 = d.box.x / f, x2 = (d.box.x + d.box.width) / f;
    const double y1 = d.box.y / f, y2 = (d.box.y + d.box.height) / f;
    const cv::Rect crop = cv::Rect(cv::Point(static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(y1))),
                                   cv::Point(static_cast<int>(std::ceil(x2)), static_cast<int>(std::ceil(y2)))) &
                          cells;
    if (crop.empty()) continue;
    // Everything outside the crop is 0, so only a window with a zero margin of one cell is
    // upsampled: bilinear at a whole factor gives there what the full-size resize gives.
    const cv::Rect window = cv::Rect(crop.x - 1, crop.y - 1, crop.width + 2, crop.height + 2) & cells;
    cv::Mat prob(window.size(), CV_32F, cv::Scalar(0));
    for (int r = crop.y; r < crop.br().y; ++r)
      for (int c = crop.x; c < crop.br().x; ++c) {
        const std::size_t at = static_cast<std::size_t>(r) * mw + c;
        float logit = 0;
        for (int k = 0; k < nm; ++k) logit += d.coeffs[k] * proto[k * plane + at];
        prob.at<float>(r - window.y, c - window.x) = 1.f / (1.f + std::exp(-logit));
      }
    cv::Mat up, binary;
    cv::resize(prob, up, {window.width * f, window.height * f}, 0, 0, cv::INTER_LINEAR);
    const cv::Rect up_rect(window.x * f, window.y * f, window.width * f, window.height * f);
    cv::Mat full(image, CV_8UC1, cv::Scalar(0));
    if (config.reference_padding) {
      // Quirk: threshold at the input size, then nearest resize of the padded array.
      cv::Mat input_mask(box.input, CV_8UC1, cv::Scalar(0));
      input_mask(up_rect).setTo(255, up > config.mask_threshold);
      cv::resize(input_mask, full, image, 0, 0, cv::INTER_NEAREST_EXACT);
    } else {
      // Resize of the unpadded region to the image (half-pixel centres as cv::resize),
      // evaluated only where the window lands; edges replicate as a ROI resize does.
      const cv::Rect src = up_rect & unpadded;
      if (src.empty()) continue;
      const double sx = static_cast<double>(box.resized.width) / image.width;
      const double sy = static_cast<double>(box.resized.height) / image.height;
      auto dstOf = [](double v, double s) { return (v + 0.5) / s - 0.5; };  // inverse of src = (dst+.5)s-.5
      const int c0 = std::max(0, static_cast<int>(std::floor(dstOf(src.x - box.left, sx))) - 1);
      const int c1 = std::min(image.width, static_cast<int>(std::ceil(dstOf(src.br().x - box.left, sx))) + 2);
      const int r0 = std::max(0, static_cast<int>(std::floor(dstOf(src.y - box.top, sy))) - 1);
      const int r1 = std::min(image.height, static_cast<int>(std::ceil(dstOf(src.br().y - box.top, sy))) + 2);
      if (c0 >= c1 || r0 >= r1) continue;
      const cv::Matx23d src_from_dst(sx, 0, (c0 + 0.5) * sx - 0.5 + box.left - src.x,  //
                                     0, sy, (r0 + 0.5) * sy - 0.5 + box.top - src.y);
      cv::Mat at_image;
      cv::warpAffine(up(src - up_rect.tl()), at_image, src_from_dst, {c1 - c0, r1 - r0},
                     cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
      full(cv::Rect(c0, r0, c1 - c0, r1 - r0)).setTo(255, at_image > config.mask_threshold);
    }
    Segment seg = segmentFromMask(full);
    if (seg.area > 0) segs.items.push_back(std::move(seg));
  }
  sortByAreaDescending(segs);
  return segs;
}

std::unique_ptr<Segmenter> makeFastSamSegmenter(const FastSamConfig& config, cv::Size image_size) {
  config.validate();
  return std::make_unique<FastSamSegmenter>(config, image_size);
}

}  // namespace tango::perception
