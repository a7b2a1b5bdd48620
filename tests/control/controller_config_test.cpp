#include "control/controller_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"

namespace tango::control {
namespace {

TEST(TangoControllerConfig, DefaultsAreTheReferenceEvaluation) {
  const TangoControllerConfig c;
  EXPECT_DOUBLE_EQ(c.v_m, 0.05);  // docs/reference.md §11.7
  EXPECT_DOUBLE_EQ(c.kp, 0.25);
  EXPECT_EQ(c.min_free_cells, 10);  // docs/reference.md §11.3 step 2
  EXPECT_DOUBLE_EQ(c.fallback.gain, 1.0);  // docs/reference.md §11.8: gain 1, tao 10, 0.01 m
  EXPECT_DOUBLE_EQ(c.fallback.tau, 10.0);
  EXPECT_DOUBLE_EQ(c.fallback.v_m, 0.01);
  EXPECT_DOUBLE_EQ(c.fallback.degenerate_v_m, 0.01);
  const RoboHopConfig r;
  EXPECT_DOUBLE_EQ(r.gain, 1.0);  // docs/reference.md §12.6: the robohop method uses gain 1, tao 5
  EXPECT_DOUBLE_EQ(r.tau, 5.0);
  EXPECT_NO_THROW(c.validate());
}

TEST(TangoControllerConfig, EveryFieldSurvivesAYamlRoundTrip) {
  TangoControllerConfig a;
  a.bev.robot_height_m = 0.8;
  a.bev.erosion_cells = 3;
  a.kp = 0.4;
  a.auto_switch = false;
  a.fallback.tau = 5.0;
  a.reference_compat = true;
  const std::string yaml = configToYaml(a);
  TangoControllerConfig b;
  loadYamlText(b, yaml);
  EXPECT_EQ(toJson(fieldsOf(a)), toJson(fieldsOf(b)));
  EXPECT_TRUE(b.reference_compat);
  EXPECT_DOUBLE_EQ(b.bev.robot_height_m, 0.8);
}

TEST(TangoControllerConfig, RejectsUnknownKeysAndBadValues) {
  TangoControllerConfig c;
  EXPECT_THROW(loadYamlText(c, "bev:\n  nope: 1\n"), Error);
  EXPECT_THROW(applyOverrides(c, {"path_stride=0"}), Error);
  EXPECT_THROW(applyOverrides(c, {"fallback.tau=-1"}), Error);
  EXPECT_THROW(applyOverrides(c, {"bev.blur_cells=4"}), Error);
  EXPECT_THROW(applyOverrides(c, {"time_delta_s=0"}), Error);
  RoboHopConfig r;
  r.gain = NAN;
  EXPECT_THROW(r.validate(), Error);
}

}  // namespace
}  // namespace tango::control
