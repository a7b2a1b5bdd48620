#include "eval/provenance.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/version.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

TEST(Provenance, ConfigHashIgnoresWhatDoesNotChangeResults) {
  const EvalConfig base = loadEvalConfig("", {});
  EvalConfig c = base;
  c.threads = 7;
  c.pictures = false;
  c.record_episodes = 3;
  c.controllers = {nav::ControllerKind::kTango};
  c.max_steps = 250;  // part of every run key instead
  EXPECT_EQ(resultConfigHash(c), resultConfigHash(base));
  EvalConfig changed = base;
  changed.tango.kp = base.tango.kp + 0.1;
  EXPECT_NE(resultConfigHash(changed), resultConfigHash(base));
  EXPECT_EQ(resultConfigHash(base).size(), 16u);
}

TEST(Provenance, BackendsAreResolvedPerGoalSource) {
  const EvalConfig dnn = loadEvalConfig("", {"perception_preset=dnn"});
  const Backends gt = backendsFor(dnn, nav::GoalSourceKind::kGtTopological);
  EXPECT_EQ(gt, (Backends{"gt", "gt", "sensor", "gt"}));  // the simulator's truth, whatever the preset
  const Backends no_gt = backendsFor(dnn, nav::GoalSourceKind::kTopological);
  EXPECT_EQ(no_gt.segmenter, "dnn:" + dnn.perception.dnn.fastsam.model);
  EXPECT_EQ(no_gt.depth, "dnn:" + dnn.perception.dnn.depth_anything.model);
  const EvalConfig classical = loadEvalConfig("", {"perception_preset=classical"});
  EXPECT_EQ(backendsFor(classical, nav::GoalSourceKind::kTopological).segmenter, "classical");
}

TEST(Provenance, DatasetHashFollowsTheIndexFile) {
  const auto dir = test::tempDir("ds");
  EXPECT_THROW(evalProvenance(EvalConfig{}, dir), Error);  // not a dataset
  test::writeBytes(dir / "dataset.json", "{\"a\": 1}");
  const Provenance a = evalProvenance(EvalConfig{}, dir);
  EXPECT_EQ(a.tango_version, core::version());
  EXPECT_EQ(a.git_commit, core::gitCommit());
  test::writeBytes(dir / "dataset.json", "{\"a\": 2}");
  EXPECT_NE(evalProvenance(EvalConfig{}, dir).dataset_hash, a.dataset_hash);
}

}  // namespace
}  // namespace tango::eval
