#pragma once
// One name table per enumerated setting: it parses a name (an unknown one is a
// tango::Error listing the allowed names), names a value, and lists the names for
// `--help`, YAML comments and reports. Aliases (old spellings kept working) parse but are
// never printed.
//
// An enum opts into config fields (core/config.hpp: YAML, --set, JSON, Python) by a
// function `enumNames(E)` that argument-dependent lookup finds next to the enum:
//   enum class ControllerKind { kTango, kRoboHop };
//   const EnumNames<ControllerKind>& enumNames(ControllerKind);   // returns a static table
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace tango {

template <class E>
class EnumNames {
 public:
  struct Entry {
    E value;
    std::string name;
    bool alias = false;  // accepted when parsing, never printed
  };

  // `what` names the setting in messages ("nav.controller"). The first entry of a value
  // is its name; tango::Error on a duplicate name.
  EnumNames(std::string what, std::initializer_list<Entry> entries) : what_(std::move(what)), entries_(entries) {
    for (std::size_t i = 0; i < entries_.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        require(entries_[i].name != entries_[j].name, "{}: name '{}' listed twice", what_, entries_[i].name);
  }

  std::optional<E> tryParse(std::string_view name) const {
    for (const auto& e : entries_)
      if (e.name == name) return e.value;
    return std::nullopt;
  }
  // tango::Error "<what> = '<name>': expected one of a, b, c" (aliases listed too).
  E parse(std::string_view name) const {
    if (const auto v = tryParse(name)) return *v;
    fail("{} = '{}': expected one of {}", what_, name, list(", ", true));
  }
  const std::string& name(E value) const {
    for (const auto& e : entries_)
      if (e.value == value && !e.alias) return e.name;
    fail("{}: value {} has no name", what_, static_cast<long long>(value));
  }
  // The printed names in table order (with the aliases after them if asked).
  std::vector<std::string> names(bool with_aliases = false) const {
    std::vector<std::string> out;
    for (const auto& e : entries_)
      if (!e.alias) out.push_back(e.name);
    if (with_aliases)
      for (const auto& e : entries_)
        if (e.alias) out.push_back(e.name);
    return out;
  }
  // "a | b | c" (or with another separator), for --help and messages.
  std::string list(std::string_view separator = " | ", bool with_aliases = false) const {
    std::string out;
    for (const auto& n : names(with_aliases)) out += (out.empty() ? "" : std::string(separator)) + n;
    return out;
  }
  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::vector<Entry> entries_;
};

}  // namespace tango

namespace tango {

// The name of an enum value and the value of a name through the enum's table.
template <class E>
const std::string& enumName(E value) {
  return enumNames(value).name(value);
}
template <class E>
E parseEnum(std::string_view name) {
  return enumNames(E{}).parse(name);
}
template <class E>
std::vector<E> parseEnums(const std::vector<std::string>& names) {
  std::vector<E> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(parseEnum<E>(n));
  return out;
}

}  // namespace tango
