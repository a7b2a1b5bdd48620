#pragma once
// tango::Error: the one exception type for bad input at public entry points.
// Messages name the offending value and what was expected, e.g.
//   "bev.cell_size_m = -0.1: expected > 0".
#include <fmt/format.h>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace tango {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws tango::Error with a fmt-formatted message.
template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws tango::Error with the formatted message unless `ok`.
template <typename... Args>
void require(bool ok, fmt::format_string<Args...> format, Args&&... args) {
  if (!ok) throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws "<key> = '<value>': expected one of a, b, c" unless `value` is in `allowed`.
inline void requireOneOf(const std::string& key, const std::string& value,
                         std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  fail("{} = '{}': expected one of {}", key, value, list);
}

}  // namespace tango
