#include "topomap/index_filter.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

int argmax(const std::vector<double>& v) {
  return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());  // first maximum: smallest image
}

class VoteFilter final : public IndexFilter {
 public:
  VoteFilter(int history, int images) : history_size_(history), votes_(static_cast<std::size_t>(images), 0.0) {}
  void reset(int image) override {
    history_.clear();
    estimate_ = image;
  }
  void relocalize(int) override {}
  void clear() override { reset(0); }
  int step(const std::vector<int>& matches) override {
    require(matches.size() == votes_.size(), "vote filter: {} match counts for {} images", matches.size(), votes_.size());
    if (std::all_of(matches.begin(), matches.end(), [](int m) { return m == 0; })) return estimate_;
    history_.push_back(matches);
    while (static_cast<int>(history_.size()) > history_size_) history_.pop_front();
    std::fill(votes_.begin(), votes_.end(), 0.0);
    for (const auto& h : history_)
      for (std::size_t i = 0; i < h.size(); ++i) votes_[i] += h[i];
    estimate_ = argmax(votes_);
    return estimate_;
  }
  int estimate() const override { return estimate_; }
  std::vector<double> belief() const override {
    const double total = std::accumulate(votes_.begin(), votes_.end(), 0.0);
    std::vector<double> b = votes_;
    if (total > 0)
      for (double& x : b) x /= total;
    return b;
  }

 private:
  int history_size_;
  std::deque<std::vector<int>> history_;
  std::vector<double> votes_;
  int estimate_ = 0;
};

class BayesFilter final : public IndexFilter {
 public:
  BayesFilter(const LocalizerConfig& config, int images)
      : config_(config), kernel_(motionKernel(config)), belief_(static_cast<std::size_t>(images)),
        scratch_(belief_.size()) {
    clear();
  }
  void reset(int image) override {
    std::fill(belief_.begin(), belief_.end(), 0.0);
    belief_[static_cast<std::size_t>(image)] = 1.0;
    estimate_ = image;
    informed_ = true;
  }
  void relocalize(int image) override { reset(image); }
  void clear() override {
    std::fill(belief_.begin(), belief_.end(), 1.0 / static_cast<double>(belief_.size()));
    estimate_ = 0;
    informed_ = false;
  }
  int step(const std::vector<int>& matches) override {
    require(matches.size() == belief_.size(), "bayes filter: {} match counts for {} images", matches.size(),
            belief_.size());
    const int best = *std::max_element(matches.begin(), matches.end());
    if (informed_) predict();  // the first evidence after clear() meets the uniform belief itself
    if (best == 0) return estimate_;  // lost: the belief moves, the estimate stays
    informed_ = true;
    // exp(w·m) relative to the best image keeps the products in range.
    for (std::size_t i = 0; i < belief_.size(); ++i) belief_[i] *= std::exp(config_.match_weight * (matches[i] - best));
    normalise();
    estimate_ = argmax(belief_);
    return estimate_;
  }
  int estimate() const override { return estimate_; }
  std::vector<double> belief() const override { return belief_; }

 private:
  void predict() {
    const int n = static_cast<int>(belief_.size());
    const int back = config_.motion_backward_images;
    std::fill(scratch_.begin(), scratch_.end(), 0.0);
    for (int i = 0; i < n; ++i) {
      if (belief_[i] == 0.0) continue;
      // Moves past either end of the run are impossible: dropped, the rest renormalised.
      const int k0 = std::max(0, back - i), k1 = std::min(static_cast<int>(kernel_.size()), n - i + back);
      for (int k = k0; k < k1; ++k) scratch_[i + k - back] += belief_[i] * kernel_[k];
    }
    const double total = std::accumulate(scratch_.begin(), scratch_.end(), 0.0);
    const double u = config_.uniform_mixing / n;
    for (int i = 0; i < n; ++i) belief_[i] = (1.0 - config_.uniform_mixing) * scratch_[i] / total + u;
  }
  void normalise() {
    const double total = std::accumulate(belief_.begin(), belief_.end(), 0.0);
    for (double& x : belief_) x /= total;
  }

  LocalizerConfig config_;
  std::vector<double> kernel_;
  std::vector<double> belief_, scratch_;
  int estimate_ = 0;
  bool informed_ = false;  // evidence or a reset since clear()
};

}  // namespace

double estimateConfidence(const IndexFilter& filter, int radius) {
  const std::vector<double> belief = filter.belief();
  const int n = static_cast<int>(belief.size()), e = filter.estimate();
  double mass = 0.0;
  for (int i = std::max(0, e - radius); i <= std::min(n - 1, e + radius); ++i) mass += belief[static_cast<std::size_t>(i)];
  return std::clamp(mass, 0.0, 1.0);  // summed probabilities may exceed 1 by rounding
}

std::vector<double> motionKernel(const LocalizerConfig& c) {
  c.validate();
  const int b = c.motion_backward_images, f = c.motion_forward_images;
  std::vector<double> k(static_cast<std::size_t>(b + f + 1), 0.0);
  k[b] = c.motion_stay;
  for (int i = 0; i < b; ++i) k[i] = c.motion_backward / b;
  const double forward = 1.0 - c.motion_stay - c.motion_backward;
  for (int i = 1; i <= f; ++i) k[b + i] = forward / f;
  return k;
}

std::unique_ptr<IndexFilter> makeIndexFilter(const LocalizerConfig& config, int images) {
  config.validate();
  require(images >= 1, "index filter: {} images: expected >= 1", images);
  if (config.filter == IndexFilterKind::kVote) return std::make_unique<VoteFilter>(config.history_size, images);
  return std::make_unique<BayesFilter>(config, images);
}

}  // namespace tango::topomap
