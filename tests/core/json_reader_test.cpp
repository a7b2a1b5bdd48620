#include "core/json_reader.hpp"

#include <gtest/gtest.h>

#include "core/camera.hpp"
#include "test_util.hpp"

namespace tango {
namespace {
using nlohmann::json;

using test::errorOf;

// Before: map.json read its fields with nlohmann's get<>, which converts silently
// (version: true read as 1, goal_instance_id: -1 as 4294967295).
TEST(JsonReader, NumbersAreNotConvertedSilently) {
  const JsonReader r{"map.json"};
  const json j = json::parse(R"({"b": true, "f": 1.5, "neg": -1, "big": 5000000000, "s": "3", "i": 7})");
  EXPECT_EQ(r.integer(j, "i", "i"), 7);
  EXPECT_NE(errorOf([&] { r.integer(j, "b", "b"); }).find("map.json: 'b' = true: expected an integer"),
            std::string::npos);
  EXPECT_THROW(r.integer(j, "f", "f"), Error);
  EXPECT_THROW(r.integer(j, "s", "s"), Error);
  EXPECT_THROW(r.integer(j, "big", "big"), Error);
  EXPECT_NE(errorOf([&] { r.uint32(j, "neg", "neg"); }).find("expected an unsigned integer"), std::string::npos);
  EXPECT_THROW(r.uint32(j, "big", "big"), Error);
  EXPECT_NE(errorOf([&] { r.integerIn(j, "i", "i", 1, 5); }).find("expected an integer in [1, 5]"),
            std::string::npos);
  EXPECT_THROW(r.boolean(j, "i", "i"), Error);
  EXPECT_TRUE(r.boolean(j, "b", "b"));
  EXPECT_NE(errorOf([&] { r.integer(j, "absent", "absent"); }).find("missing key 'absent'"), std::string::npos);
  EXPECT_THROW(r.arrayOf(json::array({1, 2}), 3, "bbox"), Error);
}

// Before: `camera: {}` in map.json loaded as the default camera.
TEST(JsonReader, CompleteConfigsMustListEveryField) {
  const JsonReader r{"map.json"};
  CameraConfig camera;
  json full = json::parse(R"({"camera": {"hfov_deg": 90, "width": 64, "height": 48, "height_m": 1.0,
                                         "max_depth_m": 5, "reference_intrinsics": false}})");
  r.config(full, "camera", "camera", camera, /*complete=*/true);
  EXPECT_EQ(camera.width, 64);
  const json empty = json::parse(R"({"camera": {}})");
  EXPECT_NE(errorOf([&] { r.config(empty, "camera", "camera", camera, true); }).find("missing key 'camera.hfov_deg'"),
            std::string::npos);
  EXPECT_NO_THROW(r.config(empty, "camera", "camera", camera));  // overrides only, when not complete
  full["camera"]["width"] = "wide";
  EXPECT_THROW(r.config(full, "camera", "camera", camera, true), Error);
}

TEST(JsonReader, ParseRefusesDeepNesting) {
  EXPECT_NO_THROW(parseJsonText(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']'), "x"));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(errorOf([&] { parseJsonText(deep, "x.json"); }).find("x.json: not valid JSON: nested deeper"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { parseJsonText("{\"a\": ", "x.json"); }).find("x.json: not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace tango
