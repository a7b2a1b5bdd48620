// `tango config show [TREE]`: one settings tree after its defaults, --config FILE and --set,
// as YAML with each key's meaning as a comment (a starting point for one's own file). The
// trees are those the commands read, loaded as those commands load them.
#include <cstdio>
#include <functional>
#include <memory>

#include "command_registry.hpp"
#include "help_text.hpp"
#include "control/controller_config.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/suggest.hpp"
#include "eval/eval_config.hpp"
#include "nav/nav_config.hpp"
#include "perception/perception_config.hpp"
#include "sim/dataset_maker.hpp"
#include "topomap/map_builder.hpp"

namespace tango::app {
namespace {

struct ConfigOptions {
  std::string tree = "eval";
  std::string perception = enumName(eval::EvalConfig{}.perception_preset);
  std::string config_file;
  std::vector<std::string> overrides;
};

// `config` after the file and the overrides, as YAML.
template <class C>
std::string resolved(C config, const ConfigOptions& o) {
  if (!o.config_file.empty()) loadYamlFile(config, o.config_file);
  applyOverrides(config, o.overrides);
  return configToYaml(config);
}

struct SettingsTree {
  const char* name;
  const char* used_by;
  std::function<std::string(const ConfigOptions&)> show;
};

const std::vector<SettingsTree>& settingsTrees() {
  static const std::vector<SettingsTree> trees = {
      {"eval", "tango eval, tango perception check",
       [](const ConfigOptions& o) {
         eval::EvalConfig config = eval::loadEvalConfig(o.config_file, o.overrides);
         return configToYaml(config);
       }},
      {"dataset", "tango dataset make, tango dataset import-reference",
       [](const ConfigOptions& o) { return resolved(sim::DatasetConfig{}, o); }},
      {"map", "tango map build (map: keys)", [](const ConfigOptions& o) { return resolved(topomap::MapBuildConfig{}, o); }},
      {"perception", "the back-ends of --perception PRESET (perception: keys of map build, eval)",
       [](const ConfigOptions& o) { return resolved(perception::perceptionPreset(o.perception), o); }},
      {"controller", "tango control step",
       [](const ConfigOptions& o) { return resolved(control::TangoControllerConfig{}, o); }},
      {"navigator", "tango navigate, tango::nav::Navigator and tango.Navigator (perception: the map's when not set)",
       [](const ConfigOptions& o) { return resolved(nav::NavigatorConfig{}, o); }},
  };
  return trees;
}

std::string treeNames(const char* separator) {
  std::string names;
  for (const auto& t : settingsTrees()) names += (names.empty() ? "" : separator) + std::string(t.name);
  return names;
}

void show(const ConfigOptions& o) {
  std::vector<std::string> names;
  for (const auto& t : settingsTrees()) {
    if (o.tree == t.name) {
      std::printf("# tango config show %s: the settings of %s\n%s", t.name, t.used_by, t.show(o).c_str());
      return;
    }
    names.push_back(t.name);
  }
  fail("config show: unknown settings tree '{}'{} (trees: {})", o.tree, core::didYouMean(o.tree, names),
       treeNames(", "));
}

const CommandRegistrar kRegistrar("config", [](CLI::App& app) {
  auto o = std::make_shared<ConfigOptions>();
  auto* group = app.add_subcommand("config", "settings: every tree with its defaults and meanings");
  group->require_subcommand(1);
  auto* cmd = group->add_subcommand("show", "print one settings tree, resolved, as YAML with a comment per key");
  cmd->add_option("tree", o->tree, "settings tree: " + treeNames(" | "))->capture_default_str();
  cmd->add_option("--perception", o->perception,
                  withChoices<perception::Backend>("perception preset the perception tree starts from"))
      ->capture_default_str()
      ->check(enumCheck<perception::Backend>());
  cmd->add_option("--config", o->config_file, "YAML file to apply (e.g. configs/tango.yaml)");
  cmd->add_option("--set", o->overrides, "override a setting: key=value");
  cmd->callback([o] { show(*o); });
});

}  // namespace
}  // namespace tango::app
