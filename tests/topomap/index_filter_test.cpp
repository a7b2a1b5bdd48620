#include "topomap/index_filter.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "core/error.hpp"

namespace tango::topomap {
namespace {

// The filter on counts of matched segments, one unit of log-likelihood each.
LocalizerConfig withFilter(const std::string& filter) {
  LocalizerConfig c;
  c.filter = parseEnum<IndexFilterKind>(filter);
  c.evidence = FilterEvidence::kSegments;
  c.match_weight = 1.0;
  return c;
}

// Matches of one step: `n` segments matched to each image in [begin, end).
std::vector<int> matchesAt(int images, int begin, int end, int n = 4) {
  std::vector<int> m(static_cast<std::size_t>(images), 0);
  for (int i = begin; i < end; ++i) m[i] = n;
  return m;
}

TEST(IndexFilter, MotionKernelMovesForwardAndSumsToOne) {
  const auto k = motionKernel({});
  // Defaults: one image back (0.1), stay (0.7), two forward sharing 0.2.
  ASSERT_EQ(k.size(), 4u);
  EXPECT_DOUBLE_EQ(k[0], 0.1);
  EXPECT_DOUBLE_EQ(k[1], 0.7);
  EXPECT_DOUBLE_EQ(k[2], 0.1);
  EXPECT_DOUBLE_EQ(k[3], 0.1);
  EXPECT_NEAR(std::accumulate(k.begin(), k.end(), 0.0), 1.0, 1e-12);
}

TEST(IndexFilter, VoteIsTheModeOverTheHistoryWithSmallestImageOnTies) {
  LocalizerConfig c = withFilter("vote");
  c.history_size = 2;
  const auto f = makeIndexFilter(c, 10);
  f->reset(3);
  EXPECT_EQ(f->step(matchesAt(10, 4, 6)), 4);  // 4 and 5 tie: the smaller
  EXPECT_EQ(f->step(matchesAt(10, 5, 7)), 5);  // 5 has two steps of votes
  EXPECT_EQ(f->step(matchesAt(10, 0, 0)), 5);  // lost: kept
  EXPECT_EQ(f->step(matchesAt(10, 7, 9, 10)), 7);  // 10 votes each beat the 4 left of 5's (history of 2)
  const auto b = f->belief();
  EXPECT_NEAR(std::accumulate(b.begin(), b.end(), 0.0), 1.0, 1e-12);
}

TEST(IndexFilter, BayesFollowsARobotMovingForward) {
  const auto f = makeIndexFilter(withFilter("bayes"), 40);
  f->reset(0);
  // Four steps per image, the matches around the true image (a little wider ahead).
  for (int step = 0; step < 120; ++step) {
    const int truth = step / 4;
    const int estimate = f->step(matchesAt(40, std::max(0, truth - 1), std::min(40, truth + 3), 1));
    std::vector<int> m = matchesAt(40, std::max(0, truth - 2), std::min(40, truth + 3), 2);
    m[truth] += 3;  // the true image shares the most
    const int e = f->step(m);
    EXPECT_LE(std::abs(e - truth), 1) << "step " << step << " first " << estimate;
  }
  const auto b = f->belief();
  EXPECT_NEAR(std::accumulate(b.begin(), b.end(), 0.0), 1.0, 1e-9);
}

TEST(IndexFilter, BayesKeepsTheEstimateWhenLostAndRecoversFromAWrongPeak) {
  const auto f = makeIndexFilter(withFilter("bayes"), 30);
  f->reset(5);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(f->step(matchesAt(30, 0, 0)), 5);  // lost: the belief spreads, kept
  // Consistent evidence 12 images away wins within a few steps (uniform mixing).
  int e = 5, steps = 0;
  while (e != 17 && steps < 10) e = f->step(matchesAt(30, 17, 18, 6)), ++steps;
  EXPECT_EQ(e, 17);
  EXPECT_LE(steps, 3);
  f->clear();  // unknown: the first matched step decides
  EXPECT_EQ(f->step(matchesAt(30, 22, 23)), 22);
  f->relocalize(9);
  EXPECT_EQ(f->estimate(), 9);
}

TEST(IndexFilter, ConfidenceIsTheBeliefNearTheEstimateAndFallsWhileLost) {
  const auto f = makeIndexFilter(withFilter("bayes"), 30);
  f->reset(5);
  EXPECT_DOUBLE_EQ(estimateConfidence(*f), 1.0);
  double previous = 1.0;
  for (int i = 0; i < 10; ++i) {  // lost: the motion prior spreads the belief
    f->step(matchesAt(30, 0, 0));
    const double c = estimateConfidence(*f);
    EXPECT_LT(c, previous) << i;
    previous = c;
  }
  EXPECT_GT(previous, 0.0);
  for (int i = 0; i < 3; ++i) f->step(matchesAt(30, f->estimate(), f->estimate() + 1, 6));
  EXPECT_GT(estimateConfidence(*f), 0.99);  // matches again: sure
  const auto b = f->belief();
  EXPECT_DOUBLE_EQ(estimateConfidence(*f, 0), b[static_cast<std::size_t>(f->estimate())]);
  f->clear();  // unknown start: the uniform belief's 5 images of 30
  EXPECT_NEAR(estimateConfidence(*f), 3.0 / 30.0, 1e-12);  // the estimate is image 0: images 0-2
  const auto v = makeIndexFilter(withFilter("vote"), 30);
  v->reset(5);
  EXPECT_EQ(estimateConfidence(*v), 0.0);  // no votes yet
  v->step(matchesAt(30, 8, 10));
  EXPECT_DOUBLE_EQ(estimateConfidence(*v), 1.0);  // all votes within 2 of image 8
  v->step(matchesAt(30, 20, 22, 1));
  EXPECT_NEAR(estimateConfidence(*v), 8.0 / 10.0, 1e-12);
}

TEST(IndexFilter, RejectsBadSettings) {
  EXPECT_THROW(makeIndexFilter(withFilter("kalman"), 10), Error);
  EXPECT_THROW(makeIndexFilter({}, 0), Error);
  LocalizerConfig c;
  c.motion_stay = 0.95;  // 0.95 + 0.1 > 1
  EXPECT_THROW(c.validate(), Error);
  c = {};
  c.match_weight = 0;
  EXPECT_THROW(c.validate(), Error);
  c = {};
  c.uniform_mixing = 1.0;
  EXPECT_THROW(c.validate(), Error);
  c = {};
  c.motion_backward_images = 0;  // motion_backward 0.1 has nowhere to go
  EXPECT_THROW(c.validate(), Error);
  const auto f = makeIndexFilter({}, 5);
  EXPECT_THROW(f->step(std::vector<int>(4, 0)), Error);
}

}  // namespace
}  // namespace tango::topomap
