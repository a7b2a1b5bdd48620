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

// Before: the value was pasted into YAML text, so a newline in it set a second key.
TEST(Config, AnOverrideSetsOnlyTheKeyItNames) {
  Outer c;
  EXPECT_THROW(applyOverrides(c, {"steps=1\nflag: true"}), Error);
  EXPECT_THROW(applyOverrides(c, {"name=x\nsteps: 3"}), Error);
  EXPECT_THROW(applyOverrides(c, {"inner.gain=1\n  labels: [x]"}), Error);
  EXPECT_EQ(c.steps, 500);
  EXPECT_FALSE(c.flag);
  EXPECT_EQ(c.inner.labels.size(), 2u);
  // Characters that mean something in YAML text stay inside the one value.
  applyOverrides(c, {"name='a: b # c'"});
  EXPECT_EQ(c.name, "a: b # c");
  EXPECT_THROW(applyOverrides(c, {"steps.x=1"}), Error);      // a value, not a group
  EXPECT_THROW(applyOverrides(c, {"inner..gain=1"}), Error);  // empty component
  EXPECT_THROW(applyOverrides(c, {"=1"}), Error);
  applyOverrides(c, {"name="});
  EXPECT_EQ(c.name, "");
}

// Before: a list or mapping where a scalar is expected, or a key that is itself a list,
// escaped as a yaml-cpp exception (the CLI's "internal error", exit 2).
TEST(Config, NonScalarValuesAndKeysAreTangoErrors) {
  Outer c;
  for (const char* text : {"steps: [1, 2]\n", "steps: {a: 1}\n", "flag: [true]\n", "name: {a: b}\n",
                           "name: [a]\n", "inner:\n  gain: [0.1]\n", "inner:\n  labels: [[a]]\n",
                           "inner:\n  labels: [{a: 1}]\n", "? [a, b]\n: 1\n", "inner:\n  ? {x: 1}\n  : 2\n",
                           "camera: [1]\n"})
    EXPECT_THROW(loadYamlText(c, text), Error) << text;
  for (const char* o : {"steps={a: 1}", "steps=[1]", "inner.labels={a: 1}", "inner=5", "name=[a]"})
    EXPECT_THROW(applyOverrides(c, {o}), Error) << o;
}

// Before: YAML::LoadAll on a stray ',', ']' or '}' (the first input was found by the
// config fuzzer) reported empty documents forever and grew until memory ran out.
TEST(Config, StrayFlowTokensAndSecondDocumentsAreErrorsNotHangs) {
  Outer c;
  for (const char* text : {", 2]\ntaa: 1}}\b", ",\n", "steps: 3\n]\n", "}\n", "steps: 3\n---\nsteps: 4\n"})
    EXPECT_THROW(loadYamlText(c, text), Error) << text;
  EXPECT_NO_THROW(loadYamlText(c, ""));  // no document: nothing changes
  EXPECT_NO_THROW(loadYamlText(c, "---\nsteps: 3\n...\n"));  // one document with its markers
  EXPECT_EQ(c.steps, 3);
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
