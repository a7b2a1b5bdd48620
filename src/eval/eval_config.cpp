#include "eval/eval_config.hpp"

#include "core/error.hpp"

namespace tango::eval {

namespace {

// A list of runs to make: at least one value, each once.
template <class E>
void requireRunList(const std::string& key, const std::vector<E>& values) {
  require(!values.empty(), "{} is empty: expected at least one of {}", key, enumNames(E{}).list(", "));
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      require(values[i] != values[j], "{}: '{}' listed twice", key, enumName(values[i]));
}

}  // namespace

void EvalConfig::validate(const ConfigKey& key) const {
  requireRunList(key("controllers"), controllers);
  requireRunList(key("goal_sources"), goal_sources);
  requireRunList(key("difficulties"), difficulties);
  requireRunList(key("goals"), goals);
  require(max_steps >= 1 && max_steps <= 100000, "{} = {}: expected in [1, 100000]", key("max_steps"), max_steps);
  require(success_distance_m > 0 && success_distance_m < 100, "{} = {}: expected in (0, 100)",
          key("success_distance_m"), success_distance_m);
  require(threads >= 0 && threads <= 256, "{} = {}: expected in [0, 256]", key("threads"), threads);
  require(record_episodes >= 0, "{} = {}: expected >= 0", key("record_episodes"), record_episodes);
  perception.validate(key / "perception");
  tango.validate(key / "tango");
  robohop.validate(key / "robohop");
  map.validate(key / "map");
  topological.validate(key / "topological");
  gt_metric.validate(key / "gt_metric");
  lost_recovery.validate(key / "lost_recovery");
  render.validate(key / "render");
}

EvalConfig loadEvalConfig(const std::string& path, const std::vector<std::string>& overrides) {
  // The preset decides the perception defaults that the file's `perception:` keys edit:
  // a first pass finds it (file, then overrides), the second applies everything onto it.
  const std::string text = path.empty() ? std::string() : readTextFile(path);
  auto apply = [&](EvalConfig& config) {
    const FieldList fields = fieldsOf(config);
    if (!path.empty()) applyYaml(fields, text, path);
    for (const auto& o : overrides) applyOverride(fields, o);
  };
  EvalConfig first;
  apply(first);
  EvalConfig config;
  config.perception_preset = first.perception_preset;
  config.perception = perception::perceptionPreset(first.perception_preset);
  apply(config);
  config.validate();
  return config;
}

}  // namespace tango::eval
