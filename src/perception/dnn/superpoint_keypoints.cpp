// SuperPoint / LightGlue post-processing on plain arrays (superpoint_lightglue.hpp).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "perception/dnn/onnx_model.hpp"
#include "perception/dnn/superpoint_lightglue.hpp"

namespace tango::perception {
namespace {

constexpr int kCell = 8;

cv::Mat maxPool(const cv::Mat& m, int radius) {
  cv::Mat out;
  // dilate's default border acts as -inf, like max_pool2d's padding.
  cv::dilate(m, out, cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1}));
  return out;
}

}  // namespace

cv::Mat superPointHeatmap(const cv::Mat& scores, bool softmaxed) {
  require(scores.dims == 4 && scores.size[0] == 1 && scores.size[1] == kCell * kCell + 1 && scores.type() == CV_32F,
          "SuperPoint scores {}: expected [1,65,H/8,W/8] float", shapeString(blobShape(scores)));
  const int h = scores.size[2], w = scores.size[3];
  cv::Mat heat(h * kCell, w * kCell, CV_32F);
  std::vector<float> cell(kCell * kCell + 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float top = -INFINITY;
      for (int k = 0; k < kCell * kCell + 1; ++k) {
        cell[k] = scores.ptr<float>(0, k)[y * w + x];
        top = std::max(top, cell[k]);
      }
      if (!softmaxed) {
        double sum = 0;
        for (float& v : cell) sum += (v = std::exp(v - top));
        for (float& v : cell) v = static_cast<float>(v / sum);
      }
      for (int k = 0; k < kCell * kCell; ++k) heat.at<float>(y * kCell + k / kCell, x * kCell + k % kCell) = cell[k];
    }
  return heat;
}

cv::Mat simpleNms(const cv::Mat& heat, int radius) {
  require(heat.type() == CV_32F, "simpleNms: expected CV_32F scores");
  const cv::Mat zeros = cv::Mat::zeros(heat.size(), CV_32F);
  cv::Mat max_mask = heat == maxPool(heat, radius);
  for (int round = 0; round < 2; ++round) {
    const cv::Mat supp_mask = maxPool(max_mask, radius) > 0;
    cv::Mat supp_scores = heat.clone();
    supp_scores.setTo(0, supp_mask);
    const cv::Mat new_max = supp_scores == maxPool(supp_scores, radius);
    max_mask |= new_max & ~supp_mask;
  }
  cv::Mat out = zeros;
  heat.copyTo(out, max_mask);
  return out;
}

Keypoints selectKeypoints(const cv::Mat& heat, double threshold, int border, int max_keypoints) {
  require(heat.type() == CV_32F, "selectKeypoints: expected CV_32F scores");
  std::vector<int> idx;
  for (int r = border; r < heat.rows - border; ++r) {
    const float* p = heat.ptr<float>(r);
    for (int c = border; c < heat.cols - border; ++c)
      if (p[c] > threshold) idx.push_back(r * heat.cols + c);
  }
  const float* s = heat.ptr<float>();
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return s[a] > s[b]; });
  if (static_cast<int>(idx.size()) > max_keypoints) idx.resize(max_keypoints);
  Keypoints k;
  for (int i : idx) {
    k.points.emplace_back(static_cast<float>(i % heat.cols), static_cast<float>(i / heat.cols));
    k.scores.push_back(s[i]);
  }
  return k;
}

cv::Mat sampleDescriptors(const cv::Mat& descriptors, const std::vector<cv::Point2f>& points) {
  require(descriptors.dims == 4 && descriptors.size[0] == 1 && descriptors.type() == CV_32F,
          "SuperPoint descriptors {}: expected [1,D,H/8,W/8] float", shapeString(blobShape(descriptors)));
  const int d = descriptors.size[1], h = descriptors.size[2], w = descriptors.size[3];
  cv::Mat out(static_cast<int>(points.size()), d, CV_32F, cv::Scalar(0));
  // superpoint.py: x' = (x - s/2 + 0.5) / (w*s - s/2 - 0.5), mapped to [-1, 1] and sampled
  // with align_corners = True, i.e. at coarse pixel x' * (w - 1).
  const double s = kCell;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double gx = (points[i].x - s / 2 + 0.5) / (w * s - s / 2 - 0.5) * (w - 1);
    const double gy = (points[i].y - s / 2 + 0.5) / (h * s - s / 2 - 0.5) * (h - 1);
    const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
    const double fx = gx - x0, fy = gy - y0;
    float* row = out.ptr<float>(static_cast<int>(i));
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int x = x0 + dx, y = y0 + dy;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;  // zero padding
        const double wgt = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
        for (int c = 0; c < d; ++c) row[c] += static_cast<float>(wgt * descriptors.ptr<float>(0, c)[y * w + x]);
      }
    const double n = cv::norm(out.row(static_cast<int>(i)));
    if (n > 1e-12) out.row(static_cast<int>(i)) /= n;
  }
  return out;
}

std::vector<cv::Point2f> normalizeKeypoints(const std::vector<cv::Point2f>& points, cv::Size image) {
  require(image.width > 0 && image.height > 0, "normalizeKeypoints: image {}x{} is empty", image.width, image.height);
  const float scale = std::max(image.width, image.height) / 2.f;
  std::vector<cv::Point2f> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back((p.x - image.width / 2.f) / scale, (p.y - image.height / 2.f) / scale);
  return out;
}

std::vector<IndexMatch> filterMatchScores(const cv::Mat& scores, double threshold) {
  require(scores.dims == 2 && scores.type() == CV_32F, "filterMatchScores: expected a CV_32F matrix");
  const int n0 = scores.rows, n1 = scores.cols;
  std::vector<int> best1(n1, -1);
  std::vector<float> max1(n1, -INFINITY);
  for (int i = 0; i < n0; ++i) {
    const float* p = scores.ptr<float>(i);
    for (int j = 0; j < n1; ++j)
      if (p[j] > max1[j]) {
        max1[j] = p[j];
        best1[j] = i;
      }
  }
  std::vector<IndexMatch> out;
  for (int i = 0; i < n0; ++i) {
    const float* p = scores.ptr<float>(i);
    const int j = static_cast<int>(std::max_element(p, p + n1) - p);
    if (n1 > 0 && best1[j] == i && std::exp(p[j]) > threshold) out.emplace_back(i, j);
  }
  return out;
}

std::vector<IndexMatch> mutualNearestMatches(const cv::Mat& desc0, const cv::Mat& desc1, double min_similarity) {
  const bool same_dims = desc0.empty() || desc1.empty() || desc0.cols == desc1.cols;
  require(desc0.type() == CV_32F && desc1.type() == CV_32F && same_dims,
          "mutualNearestMatches: expected CV_32F descriptors of one size");
  if (desc0.empty() || desc1.empty()) return {};
  // Eigen's GEMM: several times faster than cv::gemm without a BLAS (2048^2 x 256).
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const cv::Mat a = desc0.isContinuous() ? desc0 : desc0.clone(), b = desc1.isContinuous() ? desc1 : desc1.clone();
  cv::Mat sim(a.rows, b.rows, CV_32F);
  Eigen::Map<RowMajor>(sim.ptr<float>(), sim.rows, sim.cols).noalias() =
      Eigen::Map<const RowMajor>(a.ptr<float>(), a.rows, a.cols) *
      Eigen::Map<const RowMajor>(b.ptr<float>(), b.rows, b.cols).transpose();
  std::vector<IndexMatch> out;
  for (const auto& [i, j] : filterMatchScores(sim, 0.0))
    if (sim.at<float>(i, j) >= min_similarity) out.emplace_back(i, j);
  return out;
}

}  // namespace tango::perception
