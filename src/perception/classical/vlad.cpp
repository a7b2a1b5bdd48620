#include "perception/classical/vlad.hpp"

#include <cmath>
#include <opencv2/core.hpp>

#include "core/error.hpp"

namespace tango::perception {
namespace {

// Nearest word of every row (squared L2 = |x|² - 2 x·c + |c|², the cross term by one GEMM).
std::vector<int> nearestWords(const cv::Mat& x, const cv::Mat& words) {
  cv::Mat cross;
  cv::gemm(x, words, 1.0, cv::noArray(), 0.0, cross, cv::GEMM_2_T);
  std::vector<float> word_norm(static_cast<std::size_t>(words.rows));
  for (int k = 0; k < words.rows; ++k) word_norm[k] = static_cast<float>(words.row(k).dot(words.row(k)));
  std::vector<int> out(static_cast<std::size_t>(x.rows));
  for (int i = 0; i < x.rows; ++i) {
    const float* c = cross.ptr<float>(i);
    int best = 0;
    float best_d = word_norm[0] - 2.f * c[0];
    for (int k = 1; k < words.rows; ++k) {
      const float d = word_norm[k] - 2.f * c[k];
      if (d < best_d) best = k, best_d = d;
    }
    out[i] = best;
  }
  return out;
}

class VladDescriber final : public PlaceDescriber {
 public:
  explicit VladDescriber(cv::Mat vocabulary) : vocabulary_(std::move(vocabulary)) {}
  std::vector<float> describe(const Observation&, const FrameFeatures& features) const override {
    const cv::Mat* local = features.localDescriptors();
    require(local != nullptr,
            "vlad place descriptor: the matcher's features have no local descriptors (use perception.place = none "
            "or dnn)");
    return vladDescriptor(vladInput(*local), vocabulary_);
  }

 private:
  cv::Mat vocabulary_;
};

}  // namespace

cv::Mat vladInput(const cv::Mat& local) {
  if (local.empty()) return cv::Mat(0, 0, CV_32F);
  require(local.channels() == 1 && (local.depth() == CV_32F || local.depth() == CV_8U),
          "vlad: local descriptors of type {}: expected CV_32FC1 or binary CV_8UC1 rows", local.type());
  cv::Mat out;
  if (local.depth() == CV_8U) {  // binary (ORB): one 0/1 float per bit, most significant bit first
    out.create(local.rows, local.cols * 8, CV_32F);
    for (int r = 0; r < local.rows; ++r) {
      const auto* in = local.ptr<std::uint8_t>(r);
      float* o = out.ptr<float>(r);
      for (int c = 0; c < local.cols; ++c)
        for (int b = 0; b < 8; ++b) o[8 * c + b] = static_cast<float>((in[c] >> (7 - b)) & 1);
    }
  } else {
    out = local.clone();
  }
  for (int r = 0; r < out.rows; ++r) {
    cv::Mat row = out.row(r);
    const double n = cv::norm(row);
    if (n > 0) row *= 1.0 / n;
  }
  return out;
}

cv::Mat trainVladVocabulary(const std::vector<cv::Mat>& inputs, const VladConfig& config) {
  config.validate();
  int width = -1;
  long total = 0;
  for (const auto& m : inputs) {
    if (m.rows == 0) continue;
    require(m.type() == CV_32FC1, "vlad vocabulary: input of type {}: expected CV_32FC1 (vladInput)", m.type());
    require(width < 0 || m.cols == width, "vlad vocabulary: descriptors of width {} and {}: expected one width", width,
            m.cols);
    width = m.cols;
    total += m.rows;
  }
  require(total >= config.words, "vlad vocabulary: {} local descriptors in the map images: expected >= {} (words)",
          total, config.words);
  // Every `stride`-th row over all images, in image order: deterministic and spread over the run.
  const long stride = std::max<long>(1, (total + config.max_training_descriptors - 1) / config.max_training_descriptors);
  cv::Mat samples(0, width, CV_32F);
  samples.reserve(static_cast<std::size_t>(total / stride + 1));
  long index = 0;
  for (const auto& m : inputs)
    for (int r = 0; r < m.rows; ++r, ++index)
      if (index % stride == 0) samples.push_back(m.row(r));
  cv::Mat labels, centers;
  // cv::kmeans draws its k-means++ seeds from the thread's cv::theRNG(): seed it, restore it after.
  cv::RNG& rng = cv::theRNG();
  const std::uint64_t saved = rng.state;
  rng.state = config.seed;
  cv::kmeans(samples, config.words, labels,
             cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, config.kmeans_iterations, 1e-4), 1,
             cv::KMEANS_PP_CENTERS, centers);
  rng.state = saved;
  return centers;
}

std::vector<float> vladDescriptor(const cv::Mat& input, const cv::Mat& vocabulary) {
  require(vocabulary.type() == CV_32FC1 && vocabulary.rows >= 1, "vlad: vocabulary must be non-empty CV_32FC1");
  const int d = vocabulary.cols;
  std::vector<float> v(static_cast<std::size_t>(vocabulary.rows) * d, 0.f);
  if (input.rows == 0) return v;
  require(input.type() == CV_32FC1 && input.cols == d, "vlad: descriptors of width {}: the vocabulary has width {}",
          input.cols, d);
  const std::vector<int> word = nearestWords(input, vocabulary);
  for (int i = 0; i < input.rows; ++i) {
    const float* x = input.ptr<float>(i);
    const float* c = vocabulary.ptr<float>(word[i]);
    float* acc = v.data() + static_cast<std::size_t>(word[i]) * d;
    for (int j = 0; j < d; ++j) acc[j] += x[j] - c[j];
  }
  double total = 0;
  for (int k = 0; k < vocabulary.rows; ++k) {  // intra-normalisation, then signed square root
    float* acc = v.data() + static_cast<std::size_t>(k) * d;
    double n = 0;
    for (int j = 0; j < d; ++j) n += static_cast<double>(acc[j]) * acc[j];
    if (n <= 0) continue;
    const double inv = 1.0 / std::sqrt(n);
    for (int j = 0; j < d; ++j) {
      const double a = acc[j] * inv;
      acc[j] = static_cast<float>(std::copysign(std::sqrt(std::abs(a)), a));
      total += std::abs(a);
    }
  }
  if (total > 0) {
    const float inv = static_cast<float>(1.0 / std::sqrt(total));  // |sign·sqrt(a)|² sums to Σ|a|
    for (float& x : v) x *= inv;
  }
  return v;
}

std::unique_ptr<PlaceDescriber> makeVladDescriber(const cv::Mat& vocabulary) {
  require(!vocabulary.empty() && vocabulary.type() == CV_32FC1,
          "vlad place descriptor: no vocabulary (the map was built without one)");
  return std::make_unique<VladDescriber>(vocabulary.clone());
}

}  // namespace tango::perception
