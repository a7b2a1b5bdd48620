#pragma once
// Option help that states a default: the value comes from the settings struct that holds it,
// so --help never retypes a default (and cannot drift from it).
#include <fmt/format.h>

#include <string>
#include <string_view>

namespace tango::app {

template <class T>
std::string withDefault(std::string_view help, const T& value) {
  return fmt::format("{} (default {})", help, value);
}

}  // namespace tango::app
