#include "eval/eval_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "test_util.hpp"

namespace tango::eval {
namespace {

TEST(EvalConfig, ShippedPaperConfigLoads) {
  const EvalConfig c = loadEvalConfig((test::sourceDir() / "configs" / "tango.yaml").string(), {});
  EXPECT_EQ(c.controllers.size(), 3u);  // robohop, tango, tango-noswitch (Table I)
  EXPECT_EQ(c.max_steps, 500);
  EXPECT_DOUBLE_EQ(c.tango.kp, 0.25);
  EXPECT_DOUBLE_EQ(c.tango.fallback.v_m, 0.01);
  EXPECT_DOUBLE_EQ(c.robohop.tau, 5.0);
}

TEST(EvalConfig, PresetDecidesPerceptionDefaultsThatKeysEdit) {
  const EvalConfig c = loadEvalConfig("", {"perception_preset=gt", "perception.traversability=geometric"});
  EXPECT_EQ(c.perception.segmenter, perception::Backend::kGt);
  EXPECT_EQ(c.perception.traversability, perception::TraversabilityBackend::kGeometric);
  EXPECT_THROW(loadEvalConfig("", {"perception_preset=magic"}), Error);
}

TEST(EvalConfig, EveryFieldSurvivesYamlRoundTrip) {
  EvalConfig a = loadEvalConfig("", {"tango.kp=0.3", "goals=[teach, alt]", "map.window=2"});
  EvalConfig b;
  loadYamlText(b, configToYaml(a));
  EXPECT_EQ(toJson(fieldsOf(a)), toJson(fieldsOf(b)));
}

}  // namespace
}  // namespace tango::eval
