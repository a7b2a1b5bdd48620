#include "eval/episode_result.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace tango::eval {

std::string RunKey::str() const {
  return fmt::format("{}|{}|{}|{}|{}|{}", episode_id, controller, goal_source, difficulty, goals, max_steps);
}

nlohmann::json toJson(const EpisodeResult& r) {
  return {{"episode", r.key.episode_id},
          {"controller", r.key.controller},
          {"goal_source", r.key.goal_source},
          {"difficulty", r.key.difficulty},
          {"goals", r.key.goals},
          {"max_steps", r.key.max_steps},
          {"perception", r.perception},
          {"start_image", r.start_image},
          {"outcome", outcomeName(r.outcome)},
          {"success", r.success()},
          {"error", r.error},
          {"steps", r.steps},
          {"start_geodesic_m", r.start_geodesic_m},
          {"final_geodesic_m", r.final_geodesic_m},
          {"path_length_m", r.path_length_m},
          {"spl", r.spl},
          {"collisions", r.collisions},
          {"fallback_fraction", r.fallback_fraction},
          {"lost_fraction", r.lost_fraction},
          {"wall_time_s", r.wall_time_s}};
}

namespace {
template <class T>
T field(const nlohmann::json& j, const char* key) {
  require(j.is_object() && j.contains(key), "result line lacks '{}'", key);
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    fail("result line: '{}' = {} has the wrong type", key, j.at(key).dump());
  }
}
}  // namespace

EpisodeResult episodeResultFromJson(const nlohmann::json& j) {
  EpisodeResult r;
  r.key.episode_id = field<std::string>(j, "episode");
  r.key.controller = field<std::string>(j, "controller");
  r.key.goal_source = field<std::string>(j, "goal_source");
  r.key.difficulty = field<std::string>(j, "difficulty");
  r.key.goals = field<std::string>(j, "goals");
  r.key.max_steps = field<int>(j, "max_steps");
  r.perception = field<std::string>(j, "perception");
  // Results written before the field existed all had a known start.
  r.start_image = j.contains("start_image") ? field<std::string>(j, "start_image") : "known";
  r.outcome = outcomeFromName(field<std::string>(j, "outcome"));
  r.error = field<std::string>(j, "error");
  r.steps = field<int>(j, "steps");
  r.start_geodesic_m = field<double>(j, "start_geodesic_m");
  r.final_geodesic_m = field<double>(j, "final_geodesic_m");
  r.path_length_m = field<double>(j, "path_length_m");
  r.spl = field<double>(j, "spl");
  r.collisions = field<int>(j, "collisions");
  r.fallback_fraction = field<double>(j, "fallback_fraction");
  r.lost_fraction = field<double>(j, "lost_fraction");
  r.wall_time_s = field<double>(j, "wall_time_s");
  return r;
}

}  // namespace tango::eval
