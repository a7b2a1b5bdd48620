#include "eval/eval_config.hpp"

#include <algorithm>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "nav/nav_modes.hpp"

namespace tango::eval {

const EnumNames<StartImage>& enumNames(StartImage) {
  static const EnumNames<StartImage> k("start image", {{StartImage::kKnown, "known"}, {StartImage::kUnknown, "unknown"}});
  return k;
}

namespace {

// Every value must be a name of E's table (core/enum_names.hpp).
template <class E>
void requireAllNames(const std::string& key, const std::vector<std::string>& values) {
  require(!values.empty(), "{} is empty: expected at least one value", key);
  const auto& table = enumNames(E{});
  for (const auto& v : values)
    require(table.tryParse(v).has_value(), "{} = '{}': expected one of {}", key, v, table.list(", ", true));
}

void requireAllOf(const std::string& key, const std::vector<std::string>& values,
                  std::initializer_list<const char*> allowed) {
  require(!values.empty(), "{} is empty: expected at least one value", key);
  for (const auto& v : values) requireOneOf(key, v, allowed);
}

}  // namespace

void EvalConfig::validate(const ConfigKey& key) const {
  requireAllNames<nav::ControllerKind>(key("controllers"), controllers);
  requireAllNames<nav::GoalSourceKind>(key("goal_sources"), goal_sources);
  requireAllOf(key("difficulties"), difficulties, {"easy", "hard", "full"});
  requireAllOf(key("goals"), goals, {"teach", "alt"});
  require(max_steps >= 1 && max_steps <= 100000, "{} = {}: expected in [1, 100000]", key("max_steps"), max_steps);
  require(success_distance_m > 0 && success_distance_m < 100, "{} = {}: expected in (0, 100)",
          key("success_distance_m"), success_distance_m);
  require(threads >= 0 && threads <= 256, "{} = {}: expected in [0, 256]", key("threads"), threads);
  require(record_episodes >= 0, "{} = {}: expected >= 0", key("record_episodes"), record_episodes);
  perception::perceptionPreset(perception_preset);  // throws on unknown names
  perception.validate(key / "perception");
  tango.validate(key / "tango");
  robohop.validate(key / "robohop");
  map.validate(key / "map");
  topological.validate(key / "topological");
  gt_metric.validate(key / "gt_metric");
  render.validate(key / "render");
}

EvalConfig loadEvalConfig(const std::string& path, const std::vector<std::string>& overrides) {
  // The preset decides the perception defaults that the file's `perception:` keys edit,
  // so find it first (file, then overrides), then apply everything in order.
  std::string preset = "classical";
  std::string text;
  if (!path.empty()) {
    text = readTextFile(path);
    try {
      const YAML::Node root = YAML::Load(text);
      if (root && root.IsMap() && root["perception_preset"]) preset = root["perception_preset"].as<std::string>();
    } catch (const YAML::Exception& e) {
      fail("{}: not valid YAML: {}", path, e.what());
    }
  }
  for (const auto& o : overrides)
    if (o.rfind("perception_preset=", 0) == 0) preset = o.substr(std::string("perception_preset=").size());
  EvalConfig config;
  config.perception_preset = preset;
  config.perception = perception::perceptionPreset(preset);
  const FieldList fields = fieldsOf(config);
  if (!text.empty()) applyYaml(fields, text, path);
  for (const auto& o : overrides) applyOverride(fields, o);
  config.validate();
  return config;
}

}  // namespace tango::eval
