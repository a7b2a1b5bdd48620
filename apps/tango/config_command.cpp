// `tango config show`: the evaluation settings after defaults, --config FILE and --set,
// as YAML with a comment per key (a starting point for one's own config file).
#include <cstdio>
#include <memory>

#include "command_registry.hpp"
#include "core/config.hpp"
#include "eval/eval_config.hpp"

namespace tango::app {
namespace {

struct ConfigOptions {
  std::string config_file;
  std::vector<std::string> overrides;
};

const CommandRegistrar kRegistrar("config", [](CLI::App& app) {
  auto o = std::make_shared<ConfigOptions>();
  auto* group = app.add_subcommand("config", "evaluation settings");
  group->require_subcommand(1);
  auto* show = group->add_subcommand("show", "print the resolved settings as YAML");
  show->add_option("--config", o->config_file, "YAML file to apply (e.g. configs/tango.yaml)");
  show->add_option("--set", o->overrides, "override a setting: key=value");
  show->callback([o] {
    eval::EvalConfig config = eval::loadEvalConfig(o->config_file, o->overrides);
    std::printf("%s", configToYaml(config).c_str());
  });
});

}  // namespace
}  // namespace tango::app
