#include "perception/dnn/superpoint_lightglue.hpp"

#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/onnx_model.hpp"

namespace tango::perception {
namespace {

constexpr int kCell = 8;

// Net input size: long side resize_long_side (0 = unchanged), sides rounded.
cv::Size netSize(cv::Size image, int long_side) {
  if (long_side <= 0) return image;
  const double s = static_cast<double>(long_side) / std::max(image.width, image.height);
  return {static_cast<int>(std::lround(image.width * s)), static_cast<int>(std::lround(image.height * s))};
}

class SuperPointLightGlue final : public SegmentMatcher {
 public:
  SuperPointLightGlue(const SuperPointConfig& sp, const LightGlueConfig& lg, cv::Size image_size)
      : sp_(sp), lg_(lg), superpoint_(sp.model, "SuperPoint", {"image"}, {"scores", "descriptors"}) {
    if (!lg.model.empty())
      lightglue_.emplace(lg.model, "LightGlue", std::vector<std::string>{"kpts0", "kpts1", "desc0", "desc1"},
                         std::vector<std::string>{"scores"});
    Observation warm_up;
    warm_up.rgb = cv::Mat(image_size, CV_8UC3, cv::Scalar::all(0));
    const auto f = extract(warm_up, Segments{});
    const auto& features = static_cast<const SuperPointFeatures&>(*f);
    if (lightglue_) {
      // Four dummy keypoints (padded or cut to a fixed-size export) check its signature.
      SuperPointFeatures dummy;
      dummy.net_size = features.net_size;
      dummy.image_size = image_size;
      for (int i = 0; i < 4; ++i) {
        dummy.net.points.emplace_back(10.f * i, 5.f * i);
        dummy.keypoints.emplace_back(10.f * i, 5.f * i);
      }
      dummy.descriptors = cv::Mat(4, features.descriptors.cols, CV_32F, cv::Scalar(0.0625));
      lightGlueMatches(dummy, dummy);
    }
  }

  std::shared_ptr<const FrameFeatures> extract(const Observation& obs, const Segments& segments) const override {
    validateObservation(obs, "SuperPoint extractor");
    const cv::Size net = netSize(obs.rgb.size(), sp_.resize_long_side);
    require(net.width >= 2 * kCell && net.height >= 2 * kCell, "SuperPoint: net input {}x{} is below 16x16",
            net.width, net.height);
    cv::Mat rgb_f, gray, resized;
    obs.rgb.convertTo(rgb_f, CV_32F, 1.0 / 255.0);
    cv::transform(rgb_f, gray, cv::Matx13f(0.299f, 0.587f, 0.114f));  // RGB order
    if (net == obs.rgb.size())
      resized = gray;
    else
      cv::resize(gray, resized, net, 0, 0, net.width > obs.rgb.cols ? cv::INTER_LINEAR : cv::INTER_AREA);
    const cv::Mat blob(std::vector<int>{1, 1, net.height, net.width}, CV_32F, resized.data);
    const std::vector<cv::Mat> out = superpoint_.run({blob});
    const int hc = net.height / kCell, wc = net.width / kCell;
    superpoint_.requireShape(0, out[0], {1, kCell * kCell + 1, hc, wc});
    superpoint_.requireShape(1, out[1], {1, -1, hc, wc});
    auto f = std::make_shared<SuperPointFeatures>();
    f->net_size = net;
    f->image_size = obs.rgb.size();
    const cv::Mat heat = simpleNms(superPointHeatmap(out[0], sp_.scores_softmaxed), sp_.nms_radius);
    f->net = selectKeypoints(heat, sp_.detection_threshold, sp_.remove_borders, sp_.max_keypoints);
    f->descriptors = sampleDescriptors(out[1], f->net.points);
    // LightGlue's rescale: (k + 0.5) / scale - 0.5 per axis.
    const double sx = static_cast<double>(net.width) / obs.rgb.cols;
    const double sy = static_cast<double>(net.height) / obs.rgb.rows;
    for (const auto& p : f->net.points)
      f->keypoints.emplace_back(static_cast<float>((p.x + 0.5) / sx - 0.5), static_cast<float>((p.y + 0.5) / sy - 0.5));
    return f;
  }

  std::vector<SegmentMatch> match(const FrameFeatures& source, const Segments& source_segments,
                                  const FrameFeatures& target, const Segments& target_segments,
                                  bool match_area) const override {
    const auto* a = dynamic_cast<const SuperPointFeatures*>(&source);
    const auto* b = dynamic_cast<const SuperPointFeatures*>(&target);
    require(a && b, "SuperPoint/LightGlue matcher: features come from another matcher's extract()");
    std::vector<PixelMatch> pixels;
    for (const auto& [i, j] : keypointMatches(*a, *b))
      pixels.push_back({{a->keypoints[i].x, a->keypoints[i].y}, {b->keypoints[j].x, b->keypoints[j].y}});
    if (pixels.empty()) return {};  // docs/reference.md §6.2 step 1
    return voteSegmentMatches(pixels, source_segments, target_segments, match_area);
  }

  std::vector<IndexMatch> keypointMatches(const SuperPointFeatures& a, const SuperPointFeatures& b) const {
    if (a.net.points.empty() || b.net.points.empty()) return {};
    if (!lightglue_) return mutualNearestMatches(a.descriptors, b.descriptors, lg_.mnn_min_similarity);
    return lightGlueMatches(a, b);
  }

 private:
  // kpts [1,N,2]: image-pixel keypoints normalised by the image size, as LightGlue's
  // extract() + normalize_keypoints do; desc [1,N,D]; padded
  // with zeros (or truncated, keypoints are best first) to a fixed-size export's count.
  std::pair<cv::Mat, cv::Mat> lightGlueInputs(const SuperPointFeatures& f, int n) const {
    const int have = static_cast<int>(f.net.points.size()), d = f.descriptors.cols;
    cv::Mat kpts({1, n, 2}, CV_32F, cv::Scalar(0)), desc({1, n, d}, CV_32F, cv::Scalar(0));
    const std::vector<cv::Point2f> normalized = normalizeKeypoints(f.keypoints, f.image_size);
    for (int i = 0; i < std::min(n, have); ++i) {
      float* k = kpts.ptr<float>(0, i);
      k[0] = normalized[i].x;
      k[1] = normalized[i].y;
      f.descriptors.row(i).copyTo(cv::Mat(1, d, CV_32F, desc.ptr<float>(0, i)));
    }
    return {kpts, desc};
  }

  std::vector<IndexMatch> lightGlueMatches(const SuperPointFeatures& a, const SuperPointFeatures& b) const {
    const int na = static_cast<int>(a.net.points.size()), nb = static_cast<int>(b.net.points.size());
    const int n0 = lg_.num_keypoints > 0 ? lg_.num_keypoints : na, n1 = lg_.num_keypoints > 0 ? lg_.num_keypoints : nb;
    const auto [k0, d0] = lightGlueInputs(a, n0);
    const auto [k1, d1] = lightGlueInputs(b, n1);
    const cv::Mat out = lightglue_->run({k0, k1, d0, d1})[0];
    const bool dustbins = out.dims == 3 && out.size[1] == n0 + 1 && out.size[2] == n1 + 1;
    if (!dustbins) lightglue_->requireShape(0, out, {1, n0, n1});
    const cv::Mat all(out.size[1], out.size[2], CV_32F, const_cast<float*>(out.ptr<float>()));
    std::vector<IndexMatch> matches;
    for (const auto& m : filterMatchScores(all(cv::Rect(0, 0, n1, n0)), lg_.filter_threshold))
      if (m.first < na && m.second < nb) matches.push_back(m);  // drop padding
    return matches;
  }

  SuperPointConfig sp_;
  LightGlueConfig lg_;
  OnnxModel superpoint_;
  std::optional<OnnxModel> lightglue_;
};

}  // namespace

std::unique_ptr<SegmentMatcher> makeSuperPointLightGlue(const SuperPointConfig& superpoint,
                                                        const LightGlueConfig& lightglue, cv::Size image_size) {
  superpoint.validate();
  lightglue.validate();
  return std::make_unique<SuperPointLightGlue>(superpoint, lightglue, image_size);
}

}  // namespace tango::perception
