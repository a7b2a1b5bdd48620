#pragma once
// Typed, checked access to the JSON documents tango reads back (episodes, datasets, maps):
// every failure is a tango::Error "<file>: '<dotted.key>' = <value>: expected ...", never
// a silent conversion (a bool read as 1, -1 read as 4294967295) or a nlohmann exception.
// A new field of any format reads through one of these, so it is checked the same way.
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"

namespace tango {

inline constexpr int kMaxJsonDepth = 64;  // tango's documents nest 5 levels; more is damage

// Parses a JSON document; tango::Error "<origin>: not valid JSON: ..." if it is not one or
// nests deeper than kMaxJsonDepth (deeper documents would overflow the stack of the
// recursive code that prints or converts them).
inline nlohmann::json parseJsonText(const std::string& text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text, [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      require(depth <= kMaxJsonDepth, "{}: not valid JSON: nested deeper than {} levels", origin, kMaxJsonDepth);
      return true;
    });
  } catch (const nlohmann::json::exception& e) {
    fail("{}: not valid JSON: {}", origin, e.what());
  }
}

struct JsonReader {
  std::string origin;  // file name for messages

  const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& path) const {
    require(j.is_object() && j.contains(key), "{}: missing key '{}'", origin, path);
    return j.at(key);
  }
  void checkFormat(const nlohmann::json& j, const char* format, int version) const {
    checkFormat(j, format, version, version);
  }
  // The document's version, which must lie in [oldest, newest].
  int checkFormat(const nlohmann::json& j, const char* format, int oldest, int newest) const {
    require(j.is_object(), "{}: expected a JSON object", origin);
    const std::string f = string(j, "format", "format");
    require(f == format, "{}: format = '{}': expected '{}'", origin, f, format);
    const int v = integer(j, "version", "version");
    if (oldest == newest)
      require(v == newest, "{}: version = {}: expected {} (written by another tango version?)", origin, v, newest);
    require(v >= oldest && v <= newest, "{}: version = {}: expected {} to {} (written by another tango version?)",
            origin, v, oldest, newest);
    return v;
  }
  // A string that may be absent (older format versions): `fallback` then.
  std::string optionalString(const nlohmann::json& j, const char* key, const std::string& path,
                             const std::string& fallback) const {
    return j.is_object() && j.contains(key) ? string(j, key, path) : fallback;
  }
  const nlohmann::json& object(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_object(), "{}: '{}': expected an object", origin, path);
    return v;
  }
  const nlohmann::json& array(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_array(), "{}: '{}': expected an array", origin, path);
    return v;
  }
  // An array of exactly `n` elements.
  const nlohmann::json& arrayOf(const nlohmann::json& v, std::size_t n, const std::string& path) const {
    require(v.is_array() && v.size() == n, "{}: '{}' = {}: expected an array of {} values", origin, path,
            v.dump().substr(0, 80), n);
    return v;
  }
  bool boolean(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_boolean(), "{}: '{}' = {}: expected true or false", origin, path, v.dump().substr(0, 80));
    return v.get<bool>();
  }
  double numberValue(const nlohmann::json& v, const std::string& path) const {
    require(v.is_number() && std::isfinite(v.get<double>()), "{}: '{}' = {}: expected a finite number", origin, path,
            v.dump().substr(0, 80));
    return v.get<double>();
  }
  double number(const nlohmann::json& j, const char* key, const std::string& path) const {
    return numberValue(at(j, key, path), path);
  }
  // An integer in [lo, hi] (JSON numbers with a fraction, bools and strings are errors).
  std::int64_t integerValue(const nlohmann::json& v, const std::string& path,
                            std::int64_t lo = std::numeric_limits<int>::min(),
                            std::int64_t hi = std::numeric_limits<int>::max()) const {
    const bool integral = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                                                 : v.is_number_integer();
    require(integral && v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi,
            "{}: '{}' = {}: expected an integer in [{}, {}]", origin, path, v.dump().substr(0, 80), lo, hi);
    return v.get<std::int64_t>();
  }
  int integer(const nlohmann::json& j, const char* key, const std::string& path) const {
    return static_cast<int>(integerValue(at(j, key, path), path));
  }
  int integerIn(const nlohmann::json& j, const char* key, const std::string& path, int lo, int hi) const {
    return static_cast<int>(integerValue(at(j, key, path), path, lo, hi));
  }
  std::uint64_t uint64Value(const nlohmann::json& v, const std::string& path) const {
    require(v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0),
            "{}: '{}' = {}: expected an unsigned integer", origin, path, v.dump().substr(0, 80));
    return v.get<std::uint64_t>();
  }
  std::uint64_t uint64(const nlohmann::json& j, const char* key, const std::string& path) const {
    return uint64Value(at(j, key, path), path);
  }
  std::uint32_t uint32Value(const nlohmann::json& v, const std::string& path) const {
    const std::uint64_t u = uint64Value(v, path);
    require(u <= std::numeric_limits<std::uint32_t>::max(), "{}: '{}' = {}: expected < 2^32", origin, path, u);
    return static_cast<std::uint32_t>(u);
  }
  std::uint32_t uint32(const nlohmann::json& j, const char* key, const std::string& path) const {
    return uint32Value(at(j, key, path), path);
  }
  std::string stringValue(const nlohmann::json& v, const std::string& path) const {
    require(v.is_string(), "{}: '{}' = {}: expected a string", origin, path, v.dump().substr(0, 80));
    return v.get<std::string>();
  }
  std::string string(const nlohmann::json& j, const char* key, const std::string& path) const {
    return stringValue(at(j, key, path), path);
  }
  Vec3d vec3(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_array() && v.size() == 3, "{}: '{}' = {}: expected [x, y, z]", origin, path, v.dump().substr(0, 80));
    return {numberValue(v[0], path + "[0]"), numberValue(v[1], path + "[1]"), numberValue(v[2], path + "[2]")};
  }
  // Applies the object at `key` onto a config struct (unknown keys are errors) and
  // validates it. `complete`: every field must be present (files tango wrote itself hold
  // them all, so a missing one is damage, not "use the default").
  template <class C>
  void config(const nlohmann::json& j, const char* key, const std::string& path, C& out, bool complete = false) const {
    const auto& v = object(j, key, path);
    try {
      const FieldList fields = fieldsOf(out);
      if (complete) requireAllKeys(fields, v, path);
      applyJson(fields, v, origin + " [" + path + "]");
      out.validate(ConfigKey(path));
    } catch (const Error& err) {
      if (std::string(err.what()).find(origin) == 0) throw;
      fail("{} [{}]: {}", origin, path, err.what());
    }
  }

 private:
  void requireAllKeys(const FieldList& fields, const nlohmann::json& v, const std::string& path) const {
    for (const auto& e : fields.entries) {
      const std::string sub = path + "." + e.key;
      require(v.contains(e.key), "{}: missing key '{}'", origin, sub);
      if (e.child && v.at(e.key).is_object()) requireAllKeys(*e.child, v.at(e.key), sub);
    }
  }
};

}  // namespace tango
