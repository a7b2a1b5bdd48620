#include "core/enum_names.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"

namespace tango {
namespace {

enum class Mode { kFast, kSafe, kOff };

const EnumNames<Mode>& enumNames(Mode) {
  static const EnumNames<Mode> k("demo.mode", {{Mode::kFast, "fast"}, {Mode::kSafe, "safe"}, {Mode::kOff, "off"},
                                                {Mode::kSafe, "careful", true}});
  return k;
}

struct WithMode {
  Mode mode = Mode::kSafe;
  int level = 1;
  std::vector<Mode> modes{Mode::kFast, Mode::kOff};
  void validate() const {}
  template <class V>
  void visit(V&& v) {
    v("mode", mode, "how to run");
    v("level", level, "a number");
    v("modes", modes, "modes to try");
  }
};

TEST(EnumNames, ParsesNamesAndAliasesAndNamesValues) {
  EXPECT_EQ(parseEnum<Mode>("fast"), Mode::kFast);
  EXPECT_EQ(parseEnum<Mode>("careful"), Mode::kSafe);  // an alias parses ...
  EXPECT_EQ(enumName(Mode::kSafe), "safe");            // ... but the value prints by its name
  EXPECT_EQ(enumNames(Mode{}).list(), "fast | safe | off");
  EXPECT_EQ(enumNames(Mode{}).list(", ", true), "fast, safe, off, careful");
  EXPECT_FALSE(enumNames(Mode{}).tryParse("FAST").has_value());  // names are exact
}

TEST(EnumNames, UnknownNameListsTheAllowedOnes) {
  try {
    parseEnum<Mode>("turbo");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "demo.mode = 'turbo': expected one of fast, safe, off, careful");
  }
}

TEST(EnumNames, DuplicateNameIsRefused) {
  EXPECT_THROW(EnumNames<Mode>("x", {{Mode::kFast, "a"}, {Mode::kSafe, "a"}}), Error);
}

TEST(EnumNames, ConfigFieldsGoThroughTheTable) {
  WithMode c;
  loadYamlText(c, "mode: fast\n");
  EXPECT_EQ(c.mode, Mode::kFast);
  applyOverrides(c, {"mode=careful"});
  EXPECT_EQ(c.mode, Mode::kSafe);
  // YAML and JSON write the name; both read back.
  EXPECT_NE(configToYaml(c).find("mode: safe"), std::string::npos) << configToYaml(c);
  EXPECT_EQ(toJson(fieldsOf(c)).at("mode"), "safe");
  WithMode back;
  back.mode = Mode::kOff;
  applyJson(fieldsOf(back), toJson(fieldsOf(c)), "json");
  EXPECT_EQ(back.mode, Mode::kSafe);
  try {
    loadYamlText(c, "mode: turbo\n", "cfg.yaml");
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml: 'mode' = 'turbo': expected one of fast, safe, off, careful");
  }
  EXPECT_THROW(loadYamlText(c, "mode: [fast]\n"), Error);  // not a scalar
  EXPECT_EQ(c.mode, Mode::kSafe);                          // a failed load left the field alone
}

TEST(EnumNames, ListFieldsAreListsOfNames) {
  WithMode c;
  // The doc comment lists the names from the table (never the aliases).
  EXPECT_NE(configToYaml(c).find("modes: [fast, off]  # modes to try [fast | safe | off]"), std::string::npos)
      << configToYaml(c);
  EXPECT_NE(configToYaml(c).find("mode: safe  # how to run [fast | safe | off]"), std::string::npos);
  applyOverrides(c, {"modes=[careful, fast]"});
  EXPECT_EQ(c.modes, (std::vector<Mode>{Mode::kSafe, Mode::kFast}));
  EXPECT_EQ(toJson(fieldsOf(c)).at("modes"), nlohmann::json({"safe", "fast"}));
  WithMode back;
  applyJson(fieldsOf(back), toJson(fieldsOf(c)), "json");
  EXPECT_EQ(back.modes, c.modes);
  loadYamlText(back, "modes: []\n");  // an empty list is the struct's to refuse (validate)
  EXPECT_TRUE(back.modes.empty());
  try {
    applyOverrides(c, {"modes=[fast, turbo]"});
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "override 'modes=[fast, turbo]': 'modes' = 'turbo': expected one of fast, safe, off, careful");
  }
  EXPECT_EQ(c.modes, (std::vector<Mode>{Mode::kSafe, Mode::kFast}));  // unchanged by the failed override
  EXPECT_THROW(applyOverrides(c, {"modes=fast"}), Error);             // a name, not a list
  EXPECT_THROW(applyOverrides(c, {"modes=[[fast]]"}), Error);         // a list of lists
}

}  // namespace
}  // namespace tango
