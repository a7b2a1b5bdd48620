#include "core/config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "test_util.hpp"

namespace tango {
namespace {

struct Inner {
  double gain = 0.25;
  std::vector<std::string> labels{"floor", "rug"};
  void validate(const ConfigKey& key = {}) const { require(gain >= 0, "{} = {}: expected >= 0", key("gain"), gain); }
  template <class V>
  void visit(V&& v) {
    v("gain", gain, "proportional gain");
    v("labels", labels, "category names");
  }
};

struct Outer {
  int steps = 500;
  bool flag = false;
  std::string name = "tango";
  Inner inner;
  CameraConfig camera;
  void validate(const ConfigKey& key = {}) const {
    inner.validate(key / "inner");
    camera.validate(key / "camera");
  }
  template <class V>
  void visit(V&& v) {
    v("steps", steps, "max steps");
    v("flag", flag, "a switch");
    v("name", name, "a name");
    v("inner", inner, "nested");
    v("camera", camera, "camera");
  }
};

TEST(Config, YamlOverridesOnlyPresentKeys) {
  Outer c;
  loadYamlText(c, "steps: 250\ninner:\n  gain: 0.5\n");
  EXPECT_EQ(c.steps, 250);
  EXPECT_DOUBLE_EQ(c.inner.gain, 0.5);
  EXPECT_EQ(c.name, "tango");
  EXPECT_EQ(c.inner.labels.size(), 2u);
}

TEST(Config, UnknownKeyIsErrorNamingIt) {
  Outer c;
  try {
    loadYamlText(c, "inner:\n  gian: 0.5\n", "cfg.yaml");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inner.gian"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cfg.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'gain'?"), std::string::npos) << e.what();
  }
}

TEST(Config, WrongTypeIsError) {
  Outer c;
  EXPECT_THROW(loadYamlText(c, "steps: many\n"), Error);
  EXPECT_THROW(loadYamlText(c, "inner: 3\n"), Error);
  EXPECT_THROW(loadYamlText(c, "inner:\n  labels: floor\n"), Error);
  EXPECT_THROW(loadYamlText(c, "steps: [1\n"), Error);  // not YAML
}

TEST(Config, ValidationRunsAfterLoad) {
  Outer c;
  EXPECT_THROW(loadYamlText(c, "inner:\n  gain: -1\n"), Error);
  EXPECT_THROW(loadYamlText(c, "camera:\n  hfov_deg: 200\n"), Error);
}

TEST(ConfigKey, JoinsDottedKeys) {
  EXPECT_EQ(ConfigKey()("tau"), "tau");
  EXPECT_EQ((ConfigKey("tango") / "fallback")("tau"), "tango.fallback.tau");
  EXPECT_EQ((ConfigKey() / "fallback").prefix(), "fallback");
}

TEST(Config, NestedValidationNamesTheFullKey) {
  Outer c;
  EXPECT_EQ(test::errorMessage([&] { applyOverrides(c, {"inner.gain=-1"}); }), "inner.gain = -1: expected >= 0");
  Outer d;  // c now holds the bad gain
  EXPECT_EQ(test::errorMessage([&] { loadYamlText(d, "camera:\n  hfov_deg: 200\n"); }),
            "camera.hfov_deg = 200: expected in (1, 179)");
  // A tree held deeper names the whole path; alone, a struct names its own fields.
  Inner inner;
  inner.gain = -2;
  EXPECT_EQ(test::errorMessage([&] { inner.validate(ConfigKey("outer") / "inner"); }),
            "outer.inner.gain = -2: expected >= 0");
  EXPECT_EQ(test::errorMessage([&] { inner.validate(); }), "gain = -2: expected >= 0");
}

TEST(Config, OverridesUseDottedKeys) {
  Outer c;
  applyOverrides(c, {"inner.gain=2", "camera.width=640", "name=other", "inner.labels=[a, b, c]"});
  EXPECT_DOUBLE_EQ(c.inner.gain, 2.0);
  EXPECT_EQ(c.camera.width, 640);
  EXPECT_EQ(c.name, "other");
  EXPECT_EQ(c.inner.labels.size(), 3u);
  EXPECT_THROW(applyOverrides(c, {"inner.nope=1"}), Error);
  EXPECT_THROW(applyOverrides(c, {"novalue"}), Error);
}

TEST(Config, EveryFieldSurvivesYamlRoundTrip) {
  Outer a;
  a.steps = 7;
  a.flag = true;
  a.name = "x y";
  a.inner.gain = 0.1 + 0.2;  // not exactly representable: checks full precision
  a.inner.labels = {"floor mat"};
  a.camera.hfov_deg = 90.5;
  a.camera.reference_intrinsics = true;
  const std::string yaml = configToYaml(a);
  Outer b;
  loadYamlText(b, yaml);
  EXPECT_EQ(toJson(fieldsOf(a)), toJson(fieldsOf(b))) << yaml;
}

}  // namespace
}  // namespace tango
