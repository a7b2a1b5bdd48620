// The no-gt flow with back-ends that know nothing of instance ids: segments without
// ids and a matcher that finds pixel correspondences from the RGB alone and votes
// them into segment matches (docs/reference.md §6.2). The map, localiser and planner code is the
// same as for gt; this checks it needs nothing gt-specific.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "topomap/topological_goal.hpp"
#include "topomap_fixtures.hpp"

namespace tango::topomap {
namespace {

// Segments as a predicted segmenter gives them: masks only, no instance ids.
class AnonymousSegmenter : public perception::Segmenter {
 public:
  perception::Segments segment(const Observation& obs) const override {
    perception::Segments s = gt_->segment(obs);
    for (auto& item : s.items) item.instance_id = 0;
    return s;
  }

 private:
  std::unique_ptr<perception::Segmenter> gt_ = perception::makeGtSegmenter({}, {});
};

// Column-mean grey profile of a frame: enough to find the sideways shift between two
// views of the synthetic run.
class ProfileFeatures : public perception::FrameFeatures {
 public:
  std::vector<float> profile;  // one value per column
};

class ShiftMatcher : public perception::SegmentMatcher {
 public:
  std::shared_ptr<const perception::FrameFeatures> extract(const Observation& obs,
                                                           const perception::Segments&) const override {
    auto f = std::make_shared<ProfileFeatures>();
    f->profile.assign(static_cast<std::size_t>(obs.rgb.cols), 0.f);
    for (int r = 0; r < obs.rgb.rows; ++r)
      for (int c = 0; c < obs.rgb.cols; ++c) {
        const auto& p = obs.rgb.at<cv::Vec3b>(r, c);
        f->profile[c] += (p[0] + 2.f * p[1] + 3.f * p[2]) / obs.rgb.rows;
      }
    return f;
  }
  std::vector<perception::SegmentMatch> match(const perception::FrameFeatures& source,
                                              const perception::Segments& source_segments,
                                              const perception::FrameFeatures& target,
                                              const perception::Segments& target_segments,
                                              bool match_area) const override {
    const auto& a = dynamic_cast<const ProfileFeatures&>(source).profile;
    const auto& b = dynamic_cast<const ProfileFeatures&>(target).profile;
    const int w = static_cast<int>(a.size());
    // Shift s: source column x shows what target column x - s shows (needs >= W/4 overlap).
    int best_shift = 0;
    double best = 1e30;
    for (int s = -3 * w / 4; s <= 3 * w / 4; ++s) {
      const int x0 = std::max(0, s), x1 = std::min(w, w + s);
      double sad = 0;
      for (int x = x0; x < x1; ++x) sad += std::abs(a[x] - b[x - s]);
      sad /= (x1 - x0);
      if (sad < best) best = sad, best_shift = s;
    }
    if (best > 1.0) return {};  // no overlap found
    std::vector<perception::PixelMatch> pixels;
    for (int y = 2; y < source_segments.height; y += 8)
      for (int x = std::max(0, best_shift) + 2; x < std::min(w, w + best_shift); x += 8)
        pixels.push_back({Vec2f(x, y), Vec2f(x - best_shift, y)});
    return perception::voteSegmentMatches(pixels, source_segments, target_segments, match_area);
  }
};

TEST(NoGtFlow, LocalisesAndPlansWithAnonymousSegmentsAndVotedMatches) {
  SyntheticTeachConfig c;
  c.image_count = 24;
  const SyntheticTeachRun run = makeSyntheticTeachRun(c);
  const AnonymousSegmenter segmenter;
  const ShiftMatcher matcher;
  MapMetadata meta;
  meta.camera.width = c.width, meta.camera.height = c.height;
  const TopoMap map = buildMap(run.frames, segmenter, matcher, {}, meta);
  for (const auto& n : map.graph.nodes()) ASSERT_EQ(n.instance_id, 0u);
  int inter = 0;
  for (const auto& e : map.graph.edges()) inter += e.kind == EdgeKind::kInter;
  EXPECT_GT(inter, map.graph.nodeCount());  // objects are tracked across the window

  const int last = map.imageCount() - 1;
  const auto goal = selectGoalNode(map, last, run.frames[last].instances == static_cast<int>(run.goal_instance_id));
  ASSERT_TRUE(goal.has_value());
  EXPECT_GT(goal->iou, 0.99);
  TopologicalGoalSource source(map, matcher, goal->node, {}, 0);
  float previous = kUnknownCost;
  int max_error = 0;
  for (int j = 0; j <= last * 4; ++j) {  // a quarter image per step, as in the gt flow test
    const Observation obs = renderSyntheticView(run, j * c.step_px / 4);
    const GoalMask m = source.step(obs, segmenter.segment(obs));
    ASSERT_FALSE(m.lost) << j;
    max_error = std::max(max_error, std::abs(source.lastLocalization().image - j / 4));
    float best = kUnmatchedCost;
    for (const auto& s : m.segments) best = std::min(best, s.cost);
    EXPECT_LE(best, previous) << "step " << j;
    previous = best;
  }
  EXPECT_EQ(previous, 0.f);
  // The mode over 8 steps of history trails a moving robot: two images at most here.
  EXPECT_LE(max_error, 2);
}

}  // namespace
}  // namespace tango::topomap
