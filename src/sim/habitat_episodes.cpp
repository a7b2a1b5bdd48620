#include "sim/habitat_episodes.hpp"

#include <zlib.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "sim/json_fields.hpp"
#include "sim/reference_episodes.hpp"

namespace tango::sim {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr std::size_t kMaxJsonBytes = std::size_t{1} << 30;  // decompressed episode file

// The file's bytes, gunzipped when it starts with the gzip magic.
std::string readMaybeGzip(const fs::path& file) {
  require(fs::is_regular_file(file), "habitat episode file '{}' does not exist", file.string());
  gzFile gz = gzopen(file.c_str(), "rb");  // reads plain files unchanged too
  require(gz != nullptr, "habitat episode file '{}' cannot be opened", file.string());
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) {
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > kMaxJsonBytes) break;
  }
  int code = Z_OK;
  const std::string error = n < 0 ? gzerror(gz, &code) : "";
  gzclose(gz);
  require(n >= 0, "habitat episode file '{}' is not valid gzip: {}", file.string(), error);
  require(out.size() <= kMaxJsonBytes, "habitat episode file '{}' holds more than {} bytes of JSON", file.string(),
          kMaxJsonBytes);
  return out;
}

std::string sceneName(const std::string& scene_id) {
  const std::string file = fs::path(scene_id).filename().string();
  return file.substr(0, file.find('.'));
}

HabitatGoal goalFrom(const JsonReader& r, const json& g, const std::string& key) {
  require(g.is_object(), "{}: {}: expected an object", r.origin, key);
  HabitatGoal goal;
  goal.position = r.vec3(g, "position", key + ".position");
  if (g.contains("object_id") && !g["object_id"].is_null()) {
    const json& id = g["object_id"];
    if (id.is_number_unsigned() || id.is_number_integer())
      goal.object_id = r.uint32(g, "object_id", key + ".object_id");
    else if (id.is_string() && !id.get<std::string>().empty() &&
             id.get<std::string>().find_first_not_of("0123456789") == std::string::npos)
      goal.object_id = static_cast<std::uint32_t>(std::stoul(id.get<std::string>()));
  }
  if (g.contains("view_points")) {
    const json& vps = r.array(g, "view_points", key + ".view_points");
    for (std::size_t i = 0; i < vps.size(); ++i) {
      const std::string vk = fmt::format("{}.view_points[{}]", key, i);
      const json& state = vps[i].is_object() && vps[i].contains("agent_state") ? vps[i]["agent_state"] : vps[i];
      goal.view_points.push_back(r.vec3(state, "position", vk + ".position"));
    }
  }
  return goal;
}

}  // namespace

std::vector<HabitatEpisode> readHabitatEpisodes(const fs::path& file) {
  json doc;
  try {
    doc = json::parse(readMaybeGzip(file));
  } catch (const json::exception& e) {
    fail("habitat episode file '{}' is not valid JSON: {}", file.string(), e.what());
  }
  const JsonReader r{file.string()};
  const json& episodes = r.array(doc, "episodes", "episodes");
  require(!episodes.empty(), "habitat episode file '{}' lists no episodes", file.string());
  std::vector<HabitatEpisode> out;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const std::string key = fmt::format("episodes[{}]", i);
    const json& e = episodes[i];
    require(e.is_object(), "{}: {}: expected an object", file.string(), key);
    HabitatEpisode h;
    h.scene_id = r.string(e, "scene_id", key + ".scene_id");
    h.scene = sceneName(h.scene_id);
    require(!h.scene.empty(), "{}: {}.scene_id '{}' names no scene file", file.string(), key, h.scene_id);
    const json& id = r.at(e, "episode_id", key + ".episode_id");
    h.id = h.scene + "_" + (id.is_string() ? id.get<std::string>() : id.dump());
    h.start_position = r.vec3(e, "start_position", key + ".start_position");
    const json& q = r.array(e, "start_rotation", key + ".start_rotation");
    require(q.size() == 4, "{}: {}.start_rotation has {} values: expected [x, y, z, w]", file.string(), key, q.size());
    std::array<double, 4> wxyz{};
    for (int k = 0; k < 4; ++k)
      wxyz[(k + 1) % 4] = r.numberValue(q[static_cast<std::size_t>(k)], fmt::format("{}.start_rotation[{}]", key, k));
    try {
      h.start_yaw_rad = yawOfQuaternion(wxyz);
    } catch (const Error& err) {
      fail("{}: {}.start_rotation: {}", file.string(), key, err.what());
    }
    h.category = r.optionalString(e, "object_category", key + ".object_category", "");
    if (e.contains("goals")) {
      const json& goals = r.array(e, "goals", key + ".goals");
      for (std::size_t g = 0; g < goals.size(); ++g)
        h.goals.push_back(goalFrom(r, goals[g], fmt::format("{}.goals[{}]", key, g)));
    }
    const std::string scene_file = fs::path(h.scene_id).filename().string();
    if (h.goals.empty() && e.contains("goal_object_id") && doc.contains("goals") && doc["goals"].is_object()) {
      const json& gid = e["goal_object_id"];
      const std::string goal_key = scene_file + "_" + (gid.is_string() ? gid.get<std::string>() : gid.dump());
      if (doc["goals"].contains(goal_key)) h.goals.push_back(goalFrom(r, doc["goals"][goal_key], "goals." + goal_key));
    }
    if (h.goals.empty() && !h.category.empty() && doc.contains("goals_by_category") &&
        doc["goals_by_category"].is_object()) {
      const std::string goal_key = scene_file + "_" + h.category;
      if (doc["goals_by_category"].contains(goal_key)) {
        const json& list = r.array(doc["goals_by_category"], goal_key.c_str(), "goals_by_category." + goal_key);
        for (std::size_t g = 0; g < list.size(); ++g)
          h.goals.push_back(goalFrom(r, list[g], fmt::format("goals_by_category.{}[{}]", goal_key, g)));
      }
    }
    require(!h.goals.empty(), "{}: {} ('{}') has no goal: expected goals, or a goal_object_id / object_category "
            "found in the file's goal tables", file.string(), key, h.id);
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace tango::sim
