#include "perception/classical/feature_matcher.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/classical/descriptor_knn.hpp"

namespace tango::perception {
namespace {

cv::Ptr<cv::Feature2D> makeDetector(const FeatureMatcherConfig& config) {
  if (config.feature == FeatureKind::kOrb)
    return cv::ORB::create(config.max_keypoints, 1.2f, 8, config.orb_patch_size, 0, 2, cv::ORB::HARRIS_SCORE,
                           config.orb_patch_size, config.orb_fast_threshold);
  return cv::SIFT::create(config.max_keypoints, 3, config.sift_contrast_threshold);
}

void checkSegments(const Segments& segments, const KeypointFeatures& features, const char* which) {
  require(segments.empty() || (segments.width == features.width && segments.height == features.height),
          "classical matcher: {} segments are {}x{}, its image {}x{}: expected the same size", which, segments.width,
          segments.height, features.width, features.height);
}

const KeypointFeatures& asKeypoints(const FrameFeatures& f, const char* which) {
  const auto* k = dynamic_cast<const KeypointFeatures*>(&f);
  require(k != nullptr, "classical matcher: {} features come from another matcher back-end", which);
  return *k;
}

class FeatureMatcher final : public SegmentMatcher {
 public:
  explicit FeatureMatcher(const FeatureMatcherConfig& config) : config_(config) {}

  std::shared_ptr<const FrameFeatures> extract(const Observation& obs, const Segments& segments) const override {
    validateObservation(obs, "classical matcher");
    auto f = std::make_shared<KeypointFeatures>(extractKeypoints(obs.rgb, config_));
    checkSegments(segments, *f, "frame");
    return f;
  }

  std::vector<SegmentMatch> match(const FrameFeatures& source, const Segments& source_segments,
                                  const FrameFeatures& target, const Segments& target_segments,
                                  bool match_area) const override {
    const auto& s = asKeypoints(source, "source");
    const auto& t = asKeypoints(target, "target");
    checkSegments(source_segments, s, "source");
    checkSegments(target_segments, t, "target");
    if (source_segments.empty() || target_segments.empty()) return {};
    const auto pixels = matchKeypoints(s, t, config_);
    if (pixels.empty()) return {};
    auto out = voteSegmentMatches(pixels, source_segments, target_segments, match_area);
    std::erase_if(out, [&](const SegmentMatch& m) { return m.votes < config_.min_votes; });
    return out;
  }

 private:
  FeatureMatcherConfig config_;
};

}  // namespace

KeypointFeatures extractKeypoints(const cv::Mat& rgb, const FeatureMatcherConfig& config) {
  require(!rgb.empty() && rgb.type() == CV_8UC3,
          "extractKeypoints: image type {} size {}x{}: expected non-empty CV_8UC3", rgb.type(), rgb.cols, rgb.rows);
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  KeypointFeatures f;
  f.feature = config.feature;
  f.width = rgb.cols;
  f.height = rgb.rows;
  cv::Mat searched = gray;
  if (config.detect_scale < 1.0)
    cv::resize(gray, searched, cv::Size(), config.detect_scale, config.detect_scale, cv::INTER_AREA);
  makeDetector(config)->detectAndCompute(searched, cv::noArray(), f.keypoints, f.descriptors);
  if (searched.cols != gray.cols || searched.rows != gray.rows) {
    // Back to the image's pixels: pixel centres sit at (i + 0.5) / scale − 0.5. OpenCV's SIFT
    // reports its points a quarter pixel of its input too far right and down (it halves the
    // coordinates of its doubled first octave), so it is given the same quarter pixel at
    // full size, as if the whole image had been searched.
    const float c = config.feature == FeatureKind::kSift ? 0.25f : 0.5f;
    const float sx = static_cast<float>(gray.cols) / static_cast<float>(searched.cols);
    const float sy = static_cast<float>(gray.rows) / static_cast<float>(searched.rows);
    for (cv::KeyPoint& k : f.keypoints) {
      k.pt = {(k.pt.x + c) * sx - c, (k.pt.y + c) * sy - c};
      k.size *= sx;
    }
  }
  // SIFT may return a few more than asked (ties at the cut); keep the strongest, deterministically.
  if (static_cast<int>(f.keypoints.size()) > config.max_keypoints) {
    std::vector<int> order(f.keypoints.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return f.keypoints[a].response > f.keypoints[b].response; });
    order.resize(config.max_keypoints);
    std::sort(order.begin(), order.end());
    std::vector<cv::KeyPoint> kps;
    cv::Mat desc(static_cast<int>(order.size()), f.descriptors.cols, f.descriptors.type());
    for (std::size_t i = 0; i < order.size(); ++i) {
      kps.push_back(f.keypoints[order[i]]);
      f.descriptors.row(order[i]).copyTo(desc.row(static_cast<int>(i)));
    }
    f.keypoints = std::move(kps);
    f.descriptors = desc;
  }
  f.packed = packDescriptors(f.descriptors);
  return f;
}

std::vector<PixelMatch> matchKeypoints(const KeypointFeatures& source, const KeypointFeatures& target,
                                       const FeatureMatcherConfig& config) {
  require(source.feature == target.feature, "matchKeypoints: source features are '{}', target '{}': expected the same",
          enumName(source.feature), enumName(target.feature));
  require(source.descriptors.rows == static_cast<int>(source.keypoints.size()) &&
              target.descriptors.rows == static_cast<int>(target.keypoints.size()),
          "matchKeypoints: descriptor rows do not match keypoint counts");
  if (static_cast<int>(source.keypoints.size()) < config.min_inliers ||
      static_cast<int>(target.keypoints.size()) < config.min_inliers)
    return {};
  const auto packed = [](const KeypointFeatures& k) { return k.packed.valid ? &k.packed : nullptr; };
  const TwoNearestBothWays nn =
      twoNearestBothWays(source.descriptors, target.descriptors, packed(source), packed(target));
  std::vector<cv::Point2f> ps, pt;
  for (std::size_t i = 0; i < nn.forward.size(); ++i) {
    const TwoNearest& f = nn.forward[i];
    if (!f.passesRatio(config.ratio)) continue;
    const TwoNearest& b = nn.backward[f.best];
    if (!b.passesRatio(config.ratio) || b.best != static_cast<int>(i)) continue;  // mutual nearest neighbours only
    ps.push_back(source.keypoints[i].pt);
    pt.push_back(target.keypoints[f.best].pt);
  }
  if (static_cast<int>(ps.size()) < config.min_inliers) return {};
  // RANSAC in OpenCV seeds its own RNG with a constant, so the inlier set is deterministic.
  std::vector<std::uint8_t> inlier;
  const cv::Mat f = cv::findFundamentalMat(ps, pt, cv::FM_RANSAC, config.ransac_threshold_px,
                                           config.ransac_confidence, inlier);
  if (f.empty() || inlier.size() != ps.size()) return {};
  std::vector<PixelMatch> out;
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (inlier[k]) out.push_back({Vec2f(ps[k].x, ps[k].y), Vec2f(pt[k].x, pt[k].y)});
  if (static_cast<int>(out.size()) < config.min_inliers ||
      static_cast<double>(out.size()) < config.min_inlier_ratio * static_cast<double>(ps.size()))
    return {};
  return out;
}

std::unique_ptr<SegmentMatcher> makeFeatureMatcher(const FeatureMatcherConfig& config) {
  config.validate();
  return std::make_unique<FeatureMatcher>(config);
}

}  // namespace tango::perception
