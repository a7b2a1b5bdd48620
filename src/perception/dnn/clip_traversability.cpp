#include "perception/dnn/clip_traversability.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/npy.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

const std::array<float, 3> kClipMean{0.48145466f, 0.4578275f, 0.40821073f};
const std::array<float, 3> kClipStd{0.26862954f, 0.26130258f, 0.27577711f};

// Rows scaled to unit length (zero rows stay zero).
void normalizeRows(cv::Mat& m) {
  for (int r = 0; r < m.rows; ++r) {
    cv::Mat row = m.row(r);
    const double n = cv::norm(row);
    if (n > 1e-12) row /= n;
  }
}

class ClipTraversability final : public Traversability {
 public:
  explicit ClipTraversability(const ClipConfig& config)
      : config_(config), model_(config.model, "CLIP image", {config.input}, {config.output}) {
    readNpy(config.text_embeddings).convertTo(text_, CV_32F);
    require(text_.dims == 2 && text_.rows == static_cast<int>(config.labels.size()),
            "CLIP text embeddings '{}': {} rows, but perception.dnn.clip.labels lists {} labels (one row each)",
            config.text_embeddings, text_.rows, config.labels.size());
    normalizeRows(text_);
    // A full batch, so a fixed-batch export with batch_size > 1 fails here, not mid-run.
    const cv::Mat blank(kClipSize, kClipSize, CV_8UC3, cv::Scalar::all(0));
    const cv::Mat e = embed(std::vector<cv::Mat>(config.batch_size, blank));
    require(e.cols == text_.cols, "{}: image embeddings have {} dims, text embeddings '{}' have {}",
            model_.describe(), e.cols, config.text_embeddings, text_.cols);
  }

  cv::Mat traversable(const Observation& obs, const Segments& segments, const cv::Mat& depth) const override {
    validateObservation(obs, "CLIP traversability");
    cv::Mat mask(obs.rgb.size(), CV_8UC1, cv::Scalar(0));
    if (segments.empty()) return mask;
    require(segments.width == obs.rgb.cols && segments.height == obs.rgb.rows,
            "CLIP traversability: segments are {}x{}, image {}x{}", segments.width, segments.height, obs.rgb.cols,
            obs.rgb.rows);
    std::vector<int> used;
    std::vector<cv::Mat> crops;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      if (segments.items[i].area <= config_.min_area_px) continue;
      used.push_back(static_cast<int>(i));
      crops.push_back(clipCrop(obs.rgb, segments.items[i].bbox));
    }
    if (used.empty()) return mask;
    cv::Mat image_embeddings(0, text_.cols, CV_32F);
    for (std::size_t b = 0; b < crops.size(); b += config_.batch_size) {
      const std::size_t e = std::min(crops.size(), b + config_.batch_size);
      image_embeddings.push_back(embed({crops.begin() + b, crops.begin() + e}));
    }
    const cv::Mat similarity = text_ * image_embeddings.t();  // labels x used segments
    const std::vector<bool> keep = selectTraversable(similarity, config_.threshold, config_.reference_argmax);
    for (std::size_t k = 0; k < used.size(); ++k)
      if (keep[k]) {
        const Segment& s = segments.items[used[k]];
        cv::Mat roi = mask(s.bbox);
        roi.setTo(1, s.mask);
      }
    return mask;
  }

 private:
  // Unit-length embeddings of 224x224 crops, one row each.
  cv::Mat embed(const std::vector<cv::Mat>& crops) const {
    const cv::Mat out = model_.run({normalizedBlob(crops, kClipMean, kClipStd, config_.swap_rb)})[0];
    model_.requireShape(0, out, {static_cast<int>(crops.size()), -1});
    cv::Mat rows = cv::Mat(out.size[0], out.size[1], CV_32F, const_cast<float*>(out.ptr<float>())).clone();
    normalizeRows(rows);
    return rows;
  }

  ClipConfig config_;
  OnnxModel model_;
  cv::Mat text_;  // labels x D, unit rows
};

}  // namespace

cv::Mat clipCrop(const cv::Mat& rgb, const cv::Rect& box) {
  require(rgb.type() == CV_8UC3 && box.area() > 0 && (box & cv::Rect(0, 0, rgb.cols, rgb.rows)) == box,
          "clipCrop: box ({}, {}, {}x{}) not inside the {}x{} RGB image", box.x, box.y, box.width, box.height, rgb.cols,
          rgb.rows);
  const cv::Mat crop = rgb(box);
  // torchvision Resize(224): short side 224, long side int(224 * long / short).
  cv::Size size;
  if (crop.cols <= crop.rows)
    size = {kClipSize, static_cast<int>(static_cast<long>(kClipSize) * crop.rows / crop.cols)};
  else
    size = {static_cast<int>(static_cast<long>(kClipSize) * crop.cols / crop.rows), kClipSize};
  cv::Mat resized;
  cv::resize(crop, resized, size, 0, 0, cv::INTER_CUBIC);
  // torchvision CenterCrop: offset int(round((size - 224) / 2)).
  const int left = static_cast<int>(std::lround((size.width - kClipSize) / 2.0));
  const int top = static_cast<int>(std::lround((size.height - kClipSize) / 2.0));
  return resized(cv::Rect(left, top, kClipSize, kClipSize)).clone();
}

std::vector<bool> selectTraversable(const cv::Mat& similarity, double threshold, bool reference_argmax) {
  require(similarity.type() == CV_32F && similarity.dims == 2, "selectTraversable: expected a CV_32F matrix");
  std::vector<bool> keep(similarity.cols, false);
  if (similarity.cols == 0) return keep;
  if (reference_argmax) {
    for (int l = 0; l < similarity.rows; ++l) {
      cv::Point best;
      cv::minMaxLoc(similarity.row(l), nullptr, nullptr, nullptr, &best);
      keep[best.x] = true;
    }
    return keep;
  }
  for (int i = 0; i < similarity.cols; ++i) {
    double best = -2;
    for (int l = 0; l < similarity.rows; ++l) best = std::max(best, static_cast<double>(similarity.at<float>(l, i)));
    keep[i] = best >= threshold;
  }
  return keep;
}

std::unique_ptr<Traversability> makeClipTraversability(const ClipConfig& config) {
  config.validate();
  return std::make_unique<ClipTraversability>(config);
}

}  // namespace tango::perception
