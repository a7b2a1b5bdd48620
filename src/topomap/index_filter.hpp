#pragma once
// Temporal filters over the teach index: each localisation step gives, per map image, how
// many query segments matched it; the filter turns these into the estimated teach image.
//   vote   the reference's (docs/reference.md §8.2): the mode of the matched images over the last
//          `history_size` steps, smallest image on ties
//   bayes  a discrete Bayes (HMM forward) filter: the belief over images is moved by a
//          forward-motion prior each step (the robot advances along the teach run) and
//          mixed with a little of the uniform belief, then weighted by
//          exp(match_weight · matches of the image); the estimate is its mode
// Both keep their estimate through lost steps (bayes still applies the motion prior).
#include <memory>
#include <vector>

#include "topomap/localizer_config.hpp"

namespace tango::topomap {


class IndexFilter {
 public:
  virtual ~IndexFilter() = default;
  // Starts over, certain of `image` (a known start, a relocalisation).
  virtual void reset(int image) = 0;
  // Matches were found only outside the first window, best at `image`: bayes starts over
  // there (its belief was close to zero), vote keeps its history (the reference).
  virtual void relocalize(int image) = 0;
  // Starts over, knowing nothing (an unknown start): the next matched step decides.
  virtual void clear() = 0;
  // One step: matches[i] = query segments matched to image i (all 0 when lost). Returns the estimate.
  virtual int step(const std::vector<int>& matches) = 0;
  virtual int estimate() const = 0;
  // Probability per image (bayes), or the normalised votes (vote).
  virtual std::vector<double> belief() const = 0;
};

// An estimate within this many teach images of the true one counts as correct (the
// evaluation's localisation share, `tango perception check`, estimateConfidence).
inline constexpr int kEstimateToleranceImages = 2;

// How sure the filter is of its estimate: the belief within ±radius images of it (bayes:
// a probability; vote: the share of its history's votes, 0 before the first match).
double estimateConfidence(const IndexFilter& filter, int radius = kEstimateToleranceImages);

// The filter of config.filter over `images` teach images. tango::Error on a bad config or images < 1.
std::unique_ptr<IndexFilter> makeIndexFilter(const LocalizerConfig& config, int images);

// The motion prior of `config`: weights of moves -motion_backward_images .. +motion_forward_images
// (index 0 = the largest step back), summing to 1.
std::vector<double> motionKernel(const LocalizerConfig& config);

}  // namespace tango::topomap
