#pragma once
// One field list per config struct feeds the YAML loader, the CLI `--set key=value`
// overrides, JSON dumps and the Python attributes (docs/architecture.md §3 "spell each field once").
//
// A config struct lists its fields once:
//   template <class V> void visit(V&& v) {
//     v("cell_size_m", cell_size_m, "edge of one BEV cell, metres");
//     v("camera", camera, "camera model");          // nested struct with its own visit()
//     v("controller", controller, "local controller"); // an enum (or a vector of one) with a name
//                                                      // table (core/enum_names.hpp): YAML and
//                                                      // `config show` list its names after the doc
//   }
// and keeps its defaults in-class and its checks in validate(const ConfigKey& key), which
// names each field as key("cell_size_m") and passes key / "camera" to a nested struct's
// validate() (core/config_key.hpp): errors then name the full dotted key the user wrote.
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/file_io.hpp"  // readTextFile
#include "core/config_key.hpp"

namespace tango {

// An enum-typed field (E or std::vector<E>), read and written as names through the
// enum's name table (enumNames(E), core/enum_names.hpp).
struct EnumFieldRef {
  bool is_list = false;                                       // std::vector<E>: a YAML list of names
  std::function<std::vector<std::string>()> get;              // the names (one for a single value)
  std::function<const std::string*(const std::vector<std::string>&)> set;  // the first unknown name
                                                                            // (field unchanged), or null
  std::string allowed;                                        // "a, b, c" for messages (with aliases)
  std::string choices;                                        // "a | b | c" for docs (no aliases)
};

template <class T>
struct IsEnumVector : std::false_type {};
template <class E>
struct IsEnumVector<std::vector<E>> : std::is_enum<E> {};
// Fields read and written through a name table: enums and vectors of enums.
template <class T>
inline constexpr bool kIsEnumField = std::is_enum_v<T> || IsEnumVector<T>::value;
// The enum of an enum field (E for E and std::vector<E>).
template <class T>
struct EnumOf {
  using type = T;
};
template <class E>
struct EnumOf<std::vector<E>> {
  using type = E;
};

using FieldPtr = std::variant<bool*, int*, double*, std::string*, std::uint64_t*,
                              std::vector<std::string>*, std::vector<double>*, std::vector<int>*, EnumFieldRef*>;

// A type-erased view of a config struct's fields (pointers into the struct).
struct FieldList {
  struct Entry {
    std::string key;
    std::string doc;
    FieldPtr ptr;                      // used when child is null
    std::shared_ptr<FieldList> child;  // nested struct
    std::shared_ptr<EnumFieldRef> enum_field;  // owns what ptr points to for enum fields
  };
  std::vector<Entry> entries;
  const Entry* find(const std::string& key) const;
};

namespace detail {
struct FieldCollector {
  FieldList* out;
  template <class T>
  void operator()(const char* key, T& field, const char* doc);
};
}  // namespace detail

template <class C>
FieldList fieldsOf(C& config) {
  FieldList list;
  config.visit(detail::FieldCollector{&list});
  return list;
}

template <class T>
void detail::FieldCollector::operator()(const char* key, T& field, const char* doc) {
  if constexpr (kIsEnumField<T>) {
    constexpr bool kList = IsEnumVector<T>::value;
    using E = typename EnumOf<T>::type;
    const auto& table = enumNames(E{});  // found by argument-dependent lookup next to the enum
    auto ref = std::make_shared<EnumFieldRef>();
    ref->is_list = kList;
    ref->get = [&field, &table] {
      if constexpr (kList) {
        std::vector<std::string> names;
        for (const E v : field) names.push_back(table.name(v));
        return names;
      } else {
        return std::vector<std::string>{table.name(field)};
      }
    };
    ref->set = [&field, &table](const std::vector<std::string>& names) -> const std::string* {
      std::vector<E> values;
      for (const auto& name : names) {
        const auto value = table.tryParse(name);
        if (!value) return &name;
        values.push_back(*value);
      }
      if constexpr (kList)
        field = std::move(values);
      else
        field = values.at(0);
      return nullptr;
    };
    ref->allowed = table.list(", ", true);
    ref->choices = table.list(" | ");
    out->entries.push_back({key, doc, FieldPtr(ref.get()), nullptr, ref});
  } else if constexpr (std::is_constructible_v<FieldPtr, T*>) {
    out->entries.push_back({key, doc, FieldPtr(&field), nullptr, nullptr});
  } else {
    auto child = std::make_shared<FieldList>(fieldsOf(field));
    out->entries.push_back({key, doc, FieldPtr(static_cast<bool*>(nullptr)), std::move(child), nullptr});
  }
}

// Applies YAML text onto the fields: only present keys change; an unknown key or a
// value of the wrong type is a tango::Error naming the dotted key. `origin` names the
// source (a file path) in messages.
void applyYaml(const FieldList& fields, const std::string& yaml_text, const std::string& origin);
// Applies one "dotted.key=value" override (value parsed as YAML).
void applyOverride(const FieldList& fields, const std::string& assignment);
// Serialises the fields as YAML (with the doc strings as comments) or JSON.
std::string toYaml(const FieldList& fields);
nlohmann::json toJson(const FieldList& fields);
void applyJson(const FieldList& fields, const nlohmann::json& json, const std::string& origin);

// Typed conveniences; each validates the struct afterwards.
template <class C>
void loadYamlText(C& config, const std::string& yaml_text, const std::string& origin = "<yaml>") {
  applyYaml(fieldsOf(config), yaml_text, origin);
  config.validate();
}
template <class C>
void loadYamlFile(C& config, const std::string& path) {
  loadYamlText(config, readTextFile(path), path);
}
template <class C>
void applyOverrides(C& config, const std::vector<std::string>& assignments) {
  const FieldList fields = fieldsOf(config);
  for (const auto& a : assignments) applyOverride(fields, a);
  config.validate();
}
// A YAML file (an empty path is none), then "key=value" overrides, then validate().
template <class C>
void applyFileAndOverrides(C& config, const std::string& path, const std::vector<std::string>& assignments) {
  const FieldList fields = fieldsOf(config);
  if (!path.empty()) applyYaml(fields, readTextFile(path), path);
  for (const auto& a : assignments) applyOverride(fields, a);
  config.validate();
}
template <class C>
std::string configToYaml(C& config) {
  return toYaml(fieldsOf(config));
}

}  // namespace tango
