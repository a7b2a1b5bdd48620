#pragma once
// Option help that states a default: the value comes from the settings struct that holds it,
// so --help never retypes a default (and cannot drift from it).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/enum_names.hpp"

namespace tango::app {

template <class T>
std::string withDefault(std::string_view help, const T& value) {
  if constexpr (std::is_enum_v<T>)
    return fmt::format("{} (default {})", help, enumName(value));
  else
    return fmt::format("{} (default {})", help, value);
}

// "help: a | b | c", the names from the enum's one table (core/enum_names.hpp).
template <class E>
std::string withChoices(std::string_view help, std::string_view separator = " | ") {
  return fmt::format("{}: {}", help, enumNames(E{}).list(separator));
}

// Accepts the names of E (aliases too) and refuses anything else, listing the names.
template <class E>
CLI::Validator enumCheck() {
  return CLI::IsMember(enumNames(E{}).names(true));
}

// `--name a,b,...`: a comma-separated list of E's names (parse with parseEnums<E>).
template <class E>
CLI::Option* addEnumListOption(CLI::App* app, const std::string& name, std::vector<std::string>& names,
                               std::string_view help) {
  return app->add_option(name, names, withChoices<E>(fmt::format("{}, comma-separated", help), ","))
      ->delimiter(',')
      ->check(enumCheck<E>());
}

}  // namespace tango::app
