#pragma once
// JSON helpers of the dataset documents (internal to src/sim); reading them back goes
// through core/json_reader.hpp (JsonReader).
#include <nlohmann/json.hpp>
#include <string>

#include "core/config.hpp"
#include "core/geometry.hpp"
#include "core/json_reader.hpp"

namespace tango::sim {

inline nlohmann::json vec3ToJson(const Vec3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

template <class C>
nlohmann::json configToJson(C config) {
  return toJson(fieldsOf(config));
}

}  // namespace tango::sim
