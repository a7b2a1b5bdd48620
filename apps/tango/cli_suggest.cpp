#include "cli_suggest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/suggest.hpp"

namespace tango::app {
namespace {

// "tango map build" for the `build` subcommand of `map`.
std::string commandPath(const CLI::App* app) {
  std::string path;
  for (; app != nullptr; app = app->get_parent())
    path = (app->get_parent() == nullptr ? std::string("tango") : app->get_name()) + (path.empty() ? "" : " " + path);
  return path;
}

std::vector<std::string> subcommandNames(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

// The option `name` ("--out", "-v") of `app` or, where options fall through, of its parents.
const CLI::Option* findOption(CLI::App* app, const std::string& name) {
  for (CLI::App* a = app; a != nullptr; a = a->get_fallthrough() ? a->get_parent() : nullptr)
    for (const CLI::Option* opt : a->get_options())
      if (!opt->get_positional() && opt->check_name(name)) return opt;
  return nullptr;
}

std::vector<std::string> optionNames(CLI::App* app) {
  std::vector<std::string> names;
  for (CLI::App* a = app; a != nullptr; a = a->get_fallthrough() ? a->get_parent() : nullptr)
    for (const CLI::Option* opt : a->get_options()) {
      for (const std::string& n : opt->get_lnames()) names.push_back("--" + n);
      for (const std::string& n : opt->get_snames()) names.push_back("-" + n);
    }
  return names;
}

CLI::App* findSubcommand(CLI::App* app, const std::string& name) {
  const auto named = app->get_subcommands([&](CLI::App* sub) { return sub->check_name(name); });
  return named.empty() ? nullptr : named.front();
}

bool hasPositionals(CLI::App* app) {
  return !app->get_options([](const CLI::Option* opt) { return opt->get_positional(); }).empty();
}

}  // namespace

std::string describeParseError(CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& args) {
  // Walk the words as CLI11 does, to the first that names no command or option.
  CLI::App* current = &app;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-') {
      const bool is_long = word.rfind("--", 0) == 0;
      const std::string name = is_long ? word.substr(0, word.find('=')) : word.substr(0, 2);
      const CLI::Option* opt = findOption(current, name);
      if (opt == nullptr)
        return fmt::format("unknown option '{}' for '{}'{} (run '{} --help' for the options)", name,
                           commandPath(current), core::didYouMean(name, optionNames(current)), commandPath(current));
      const bool value_attached = is_long ? word.find('=') != std::string::npos : word.size() > 2;
      if (opt->get_type_size_max() > 0 && !value_attached) {
        ++i;  // its value; a list option takes every word up to the next option
        while (opt->get_expected_max() > 1 && i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) ++i;
      }
      continue;
    }
    if (CLI::App* sub = findSubcommand(current, word)) {
      current = sub;
      continue;
    }
    const std::vector<std::string> commands = subcommandNames(current);
    if (!commands.empty() && !hasPositionals(current)) {
      const std::string hint = core::didYouMean(word, commands);
      return fmt::format("unknown command '{}' for '{}'{}", word, commandPath(current),
                         hint.empty() ? fmt::format(": expected one of {}", fmt::join(commands, ", ")) : hint);
    }
  }
  const std::vector<std::string> commands = subcommandNames(current);
  if (!commands.empty() && current->get_subcommands().empty() && current->get_require_subcommand_min() > 0)
    return fmt::format("'{}' needs a command: one of {}", commandPath(current), fmt::join(commands, ", "));
  return fmt::format("{} (run '{} --help' for the options)", error.what(), commandPath(current));
}

}  // namespace tango::app
