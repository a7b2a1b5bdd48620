#include "eval/perception_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "sim/dataset.hpp"
#include "sim/dataset_maker.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

// One house, one episode, small images: the whole suite stays at a few seconds.
const fs::path& dataset() {
  static const fs::path dir = [] {
    // Made fresh per process: a folder kept from an earlier build could hold an older
    // dataset format or generator.
    const fs::path d = test::processFixtureDir("perception_check_dataset") / "dataset";
    {
      sim::DatasetConfig c;
      c.houses = 1;
      c.episodes_per_house = 1;
      c.seed = 5;
      c.episode.teach_camera.width = 128;
      c.episode.teach_camera.height = 96;
      c.episode.robot_camera.width = 128;
      c.episode.robot_camera.height = 96;
      sim::makeDataset(d, c);
    }
    return d;
  }();
  return dir;
}

struct Loaded {
  sim::Episode episode;
  std::vector<Observation> teach;
  std::shared_ptr<const World> world;
};

const Loaded& loaded() {
  static const Loaded l = [] {
    Loaded out;
    const sim::DatasetIndex index = sim::loadDatasetIndex(dataset());
    const sim::EpisodeFolder f = sim::loadEpisodeFolder(dataset() / index.episodes.at(0));
    out.episode = f.episode;
    out.teach = f.frames;
    out.world = loadWorld(out.episode, sim::RenderConfig{});
    return out;
  }();
  return l;
}

PerceptionCheckOptions fastOptions() {
  PerceptionCheckOptions o;
  o.robot_stride = 3;
  o.views_per_pose = 1;
  return o;
}

// Two 4x4 segments per image: a single-segment label layout is enough to pin the counts.
perception::Segments twoSegments(int left_width) {
  cv::Mat a(4, 8, CV_8UC1, cv::Scalar(0)), b(4, 8, CV_8UC1, cv::Scalar(0));
  a(cv::Rect(0, 0, left_width, 4)).setTo(1);
  b(cv::Rect(left_width, 0, 8 - left_width, 4)).setTo(1);
  perception::Segments s;
  s.width = 8;
  s.height = 4;
  s.items = {perception::segmentFromMask(a), perception::segmentFromMask(b)};
  return s;
}

TEST(MajorityInstances, TakesTheMostCommonIdAndSmallestOnTies) {
  const perception::Segments s = twoSegments(4);
  cv::Mat ids(4, 8, CV_32SC1, cv::Scalar(7));
  ids(cv::Rect(0, 0, 1, 4)).setTo(3);      // 4 of 16 pixels of the left segment
  ids(cv::Rect(4, 0, 2, 4)).setTo(0);      // half of the right segment is 0 ...
  ids(cv::Rect(6, 0, 2, 4)).setTo(9);      // ... and half 9: tie → the smaller id, 0
  EXPECT_EQ(majorityInstances(s, ids), (std::vector<std::uint32_t>{7, 0}));
  EXPECT_THROW(majorityInstances(s, cv::Mat(4, 7, CV_32SC1, cv::Scalar(0))), Error);
  EXPECT_THROW(majorityInstances(s, cv::Mat(4, 8, CV_8UC1, cv::Scalar(0))), Error);
}

TEST(ScoreAssociation, CountsCorrectAndMatchableSegments) {
  const perception::Segments src = twoSegments(4), tgt = twoSegments(1);  // target areas 4 and 28
  const std::vector<std::uint32_t> src_ids{1, 2}, tgt_ids{1, 2};
  // Source 0 (area 16) vs target 0 (area 4): ratio 0.25, not matchable with match_area.
  // Source 1 (16) vs target 1 (28): ratio 0.57, matchable.
  const std::vector<perception::SegmentMatch> matches{{0, 1, 1.0, 1}, {1, 1, 1.0, 1}};
  const AssociationCounts area = scoreAssociation(matches, src, src_ids, tgt, tgt_ids, true);
  EXPECT_EQ(area.predicted, 2);
  EXPECT_EQ(area.correct, 1);
  EXPECT_EQ(area.matchable, 1);
  EXPECT_EQ(area.recalled, 1);
  EXPECT_DOUBLE_EQ(area.precision(), 0.5);
  EXPECT_DOUBLE_EQ(area.recall(), 1.0);
  const AssociationCounts plain = scoreAssociation(matches, src, src_ids, tgt, tgt_ids, false);
  EXPECT_EQ(plain.matchable, 2);
  EXPECT_DOUBLE_EQ(plain.recall(), 0.5);
  // Instance 0 never counts as correct.
  EXPECT_EQ(scoreAssociation(matches, src, {0, 0}, tgt, {0, 0}, false).correct, 0);
  EXPECT_THROW(scoreAssociation({{0, 5, 1.0, 1}}, src, src_ids, tgt, tgt_ids, true), Error);
  EXPECT_THROW(scoreAssociation(matches, src, {1}, tgt, tgt_ids, true), Error);
}

TEST(InterpolateTeachPose, LerpsPositionAndTurnsTheShortWay) {
  const std::vector<Pose> poses{{Vec3d(0, 0, 0), 3.0}, {Vec3d(1, 0, -2), -3.0}};
  const Pose mid = interpolateTeachPose(poses, 0.5);
  EXPECT_TRUE(mid.position.isApprox(Vec3d(0.5, 0, -1)));
  // 3 → -3 rad is a 0.283 rad left turn through pi, not 6 rad to the right.
  EXPECT_NEAR(mid.yaw_rad, 3.0 + 0.5 * (2 * M_PI - 6.0), 1e-12);
  EXPECT_EQ(interpolateTeachPose(poses, 1.0).yaw_rad, -3.0);
  EXPECT_THROW(interpolateTeachPose(poses, 1.5), Error);
  EXPECT_THROW(interpolateTeachPose(poses, -0.1), Error);
  EXPECT_THROW(interpolateTeachPose({}, 0.0), Error);
}

TEST(ScoreTraversability, PoolsIntersectionOverUnion) {
  cv::Mat p(2, 4, CV_8UC1, cv::Scalar(0)), t(2, 4, CV_8UC1, cv::Scalar(0));
  p(cv::Rect(0, 0, 3, 2)).setTo(1);
  t(cv::Rect(1, 0, 3, 2)).setTo(1);
  const IouCounts c = scoreTraversability(p, t);
  EXPECT_EQ(c.intersection_px, 4);
  EXPECT_EQ(c.union_px, 8);
  EXPECT_DOUBLE_EQ(c.iou(), 0.5);
  EXPECT_DOUBLE_EQ(IouCounts{}.iou(), 1.0);  // nothing traversable anywhere: perfect agreement
  EXPECT_THROW(scoreTraversability(p, cv::Mat(2, 3, CV_8UC1, cv::Scalar(0))), Error);
  EXPECT_THROW(scoreTraversability(p, cv::Mat(2, 4, CV_32FC1, cv::Scalar(0))), Error);
}

TEST(PerceptionCheck, GtBackEndsArePerfect) {
  const Loaded& l = loaded();
  const EvalConfig config = loadEvalConfig("", {"perception_preset=gt"});
  const PerceptionCheck c = checkEpisodePerception(*l.world, l.episode, l.teach, config, fastOptions());
  EXPECT_GT(c.association.predicted, 0);
  EXPECT_DOUBLE_EQ(c.association.precision(), 1.0);
  EXPECT_DOUBLE_EQ(c.association.recall(), 1.0);
  EXPECT_DOUBLE_EQ(c.teach_traversability.iou(), 1.0);
  EXPECT_DOUBLE_EQ(c.robot_traversability.iou(), 1.0);
  EXPECT_EQ(c.teach_traversability.images, static_cast<int>(l.teach.size()));
  EXPECT_GT(c.localization.steps, 0);
  EXPECT_GE(c.localization.accuracy(), 0.0);
  EXPECT_LE(c.localization.accuracy(), 1.0);
}

TEST(PerceptionCheck, ClassicalNumbersAreFractions) {
  const Loaded& l = loaded();
  const EvalConfig config = loadEvalConfig("", {"perception_preset=classical"});
  const PerceptionCheck c = checkEpisodePerception(*l.world, l.episode, l.teach, config, fastOptions());
  for (double v : {c.association.precision(), c.association.recall(), c.teach_traversability.iou(),
                   c.robot_traversability.iou(), c.localization.accuracy(), c.localization.lostFraction()}) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
  EXPECT_EQ(c.latency.segment_ms.size(), c.latency.traversability_ms.size());
  EXPECT_FALSE(c.latency.match_ms.empty());
}

TEST(PerceptionCheck, DatasetReportHasTableAndJson) {
  PerceptionCheckOptions o = fastOptions();
  o.episodes = 1;
  int calls = 0;
  const PerceptionCheckReport r =
      checkPerception(dataset(), loadEvalConfig("", {"perception_preset=gt"}), o, [&] { ++calls; });
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(r.episodes.size(), 1u);
  EXPECT_EQ(r.total.association.predicted, r.episodes[0].association.predicted);
  EXPECT_NE(perceptionCheckTable(r).find("| all |"), std::string::npos);
  EXPECT_DOUBLE_EQ(perceptionCheckJson(r)["total"]["association"]["precision"].get<double>(), 1.0);
}

TEST(PerceptionCheck, RejectsBadArguments) {
  const Loaded& l = loaded();
  const EvalConfig config = loadEvalConfig("", {"perception_preset=gt"});
  PerceptionCheckOptions bad;
  bad.robot_stride = 0;
  EXPECT_THROW(checkEpisodePerception(*l.world, l.episode, l.teach, config, bad), Error);
  bad = {};
  bad.views_per_pose = 0;
  EXPECT_THROW(bad.validate(), Error);
  bad = {};
  bad.episodes = -1;
  EXPECT_THROW(bad.validate(), Error);
  bad = {};
  bad.localization_tolerance = -1;
  EXPECT_THROW(bad.validate(), Error);
  std::vector<Observation> short_teach(l.teach.begin(), l.teach.begin() + 1);
  EXPECT_THROW(checkEpisodePerception(*l.world, l.episode, short_teach, config, fastOptions()), Error);
  std::vector<Observation> no_ids = l.teach;
  no_ids[0].instances = cv::Mat();
  EXPECT_THROW(checkEpisodePerception(*l.world, l.episode, no_ids, config, fastOptions()), Error);
  EXPECT_THROW(checkPerception(test::tempDir("pc_missing") / "nope", config, {}), Error);
  EXPECT_THROW(loadEvalConfig("", {"perception_preset=bogus"}), Error);
}

TEST(PerceptionCommand, PrintsJsonAndFailsWithOneLine) {
  const test::CommandRun ok =
      test::runTango("perception check --dataset " + dataset().string() + " --perception gt --robot-stride 4 --json");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  const auto json = nlohmann::json::parse(ok.output.substr(ok.output.find('{')));
  EXPECT_DOUBLE_EQ(json["total"]["association"]["recall"].get<double>(), 1.0);
  const test::CommandRun missing = test::runTango("perception check --dataset /nonexistent/tango_ds");
  EXPECT_EQ(missing.exit_code, 1);
  const test::CommandRun bad_set =
      test::runTango("perception check --dataset " + dataset().string() + " --set perception.matcher=nope");
  EXPECT_EQ(bad_set.exit_code, 1);
  EXPECT_NE(bad_set.output.find("perception.matcher"), std::string::npos) << bad_set.output;
}

}  // namespace
}  // namespace tango::eval
