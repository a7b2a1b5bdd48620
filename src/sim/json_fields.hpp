#pragma once
// Typed, checked access to the JSON documents of the dataset (internal to src/sim): every
// failure is a tango::Error "<file>: <dotted.key>: expected ...".
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"

namespace tango::sim {

inline nlohmann::json vec3ToJson(const Vec3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

template <class C>
nlohmann::json configToJson(C config) {
  return toJson(fieldsOf(config));
}

struct JsonReader {
  std::string origin;  // file name for messages

  const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& path) const {
    require(j.is_object() && j.contains(key), "{}: missing key '{}'", origin, path);
    return j.at(key);
  }
  // The document's version, which must lie in [oldest, newest].
  int checkFormat(const nlohmann::json& j, const char* format, int oldest, int newest) const {
    require(j.is_object(), "{}: expected a JSON object", origin);
    const std::string f = string(j, "format", "format");
    require(f == format, "{}: format = '{}': expected '{}'", origin, f, format);
    const int v = integer(j, "version", "version");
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
  double numberValue(const nlohmann::json& v, const std::string& path) const {
    require(v.is_number() && std::isfinite(v.get<double>()), "{}: '{}' = {}: expected a finite number", origin, path,
            v.dump());
    return v.get<double>();
  }
  double number(const nlohmann::json& j, const char* key, const std::string& path) const {
    return numberValue(at(j, key, path), path);
  }
  int integer(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_number_integer() && v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                v.get<std::int64_t>() <= std::numeric_limits<int>::max(),
            "{}: '{}' = {}: expected an integer", origin, path, v.dump());
    return v.get<int>();
  }
  std::uint64_t uint64Value(const nlohmann::json& v, const std::string& path) const {
    require(v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0),
            "{}: '{}' = {}: expected an unsigned integer", origin, path, v.dump());
    return v.get<std::uint64_t>();
  }
  std::uint64_t uint64(const nlohmann::json& j, const char* key, const std::string& path) const {
    return uint64Value(at(j, key, path), path);
  }
  std::uint32_t uint32(const nlohmann::json& j, const char* key, const std::string& path) const {
    const std::uint64_t v = uint64(j, key, path);
    require(v <= std::numeric_limits<std::uint32_t>::max(), "{}: '{}' = {}: expected < 2^32", origin, path, v);
    return static_cast<std::uint32_t>(v);
  }
  std::string stringValue(const nlohmann::json& v, const std::string& path) const {
    require(v.is_string(), "{}: '{}' = {}: expected a string", origin, path, v.dump());
    return v.get<std::string>();
  }
  std::string string(const nlohmann::json& j, const char* key, const std::string& path) const {
    return stringValue(at(j, key, path), path);
  }
  Vec3d vec3(const nlohmann::json& j, const char* key, const std::string& path) const {
    const auto& v = at(j, key, path);
    require(v.is_array() && v.size() == 3, "{}: '{}' = {}: expected [x, y, z]", origin, path, v.dump());
    return {numberValue(v[0], path + "[0]"), numberValue(v[1], path + "[1]"), numberValue(v[2], path + "[2]")};
  }
  // Applies the object at `key` onto a config struct (unknown keys are errors) and validates it.
  template <class C>
  void config(const nlohmann::json& j, const char* key, const std::string& path, C& out) const {
    const auto& v = object(j, key, path);
    try {
      applyJson(fieldsOf(out), v, origin + " [" + path + "]");
      out.validate(ConfigKey(path));
    } catch (const Error& err) {
      if (std::string(err.what()).find(origin) == 0) throw;
      fail("{} [{}]: {}", origin, path, err.what());
    }
  }
};

}  // namespace tango::sim
