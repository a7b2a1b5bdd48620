#pragma once
// Binds any config struct with a visit() field list (core/config.hpp) as a Python class:
// one attribute per field (the YAML key), a keyword constructor, __repr__, __eq__,
// to_dict()/from_dict(), to_yaml()/from_yaml() and validate(), with the defaults in the
// docstrings. Everything is driven by C::visit(), so no field is spelled here.
//
// Unknown keys and wrong value types in from_dict / the constructor raise tango.Error
// (a ValueError) naming the key; from_dict validates the result. Enum fields
// (core/enum_names.hpp) are their names (str), as in YAML.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config.hpp"
#include "core/enum_names.hpp"
#include "core/error.hpp"

namespace tango::py_bind {
namespace py = pybind11;

// Python dict → nlohmann::json through the json module (exact for bool/int/float/str/list).
// tango::Error naming the first NaN / inf number in a (nested) config value.
inline void requireFiniteNumbers(const py::handle& obj, const std::string& key) {
  if (py::isinstance<py::float_>(obj)) {
    const double v = obj.cast<double>();
    require(std::isfinite(v), "{} = {}: expected a finite number", key, v);
  } else if (py::isinstance<py::dict>(obj)) {
    for (const auto& kv : py::reinterpret_borrow<py::dict>(obj)) {
      const std::string k = py::str(kv.first);
      requireFiniteNumbers(kv.second, key.empty() ? k : key + "." + k);
    }
  } else if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    for (const auto& item : py::reinterpret_borrow<py::sequence>(obj)) requireFiniteNumbers(item, key + "[]");
  }
}

// Values json cannot encode raise tango.Error, as a bad YAML value would.
inline nlohmann::json jsonFromPython(const py::handle& obj) {
  requireFiniteNumbers(obj, "");
  std::string text;
  try {
    text = py::module_::import("json").attr("dumps")(obj).cast<std::string>();
  } catch (py::error_already_set& e) {
    fail("config value: {}: expected numbers, strings, bools, lists or dicts", std::string(py::str(e.value())));
  }
  return nlohmann::json::parse(text);
}

template <class C>
C configFromDict(const py::dict& d, const char* origin) {
  C config;
  applyJson(fieldsOf(config), jsonFromPython(d), origin);
  config.validate();
  return config;
}

// A field's value as Python sees it: enums by name, other values as their Python type
// (nested configs by reference into `self` when given, else copied).
template <class T>
py::object fieldToPython(T& field, py::handle self = py::handle()) {
  if constexpr (std::is_enum_v<T>) {
    return py::str(enumName(field));
  } else if constexpr (IsEnumVector<T>::value) {
    py::list names;
    for (const auto v : field) names.append(py::str(enumName(v)));
    return names;
  } else if (self)
    return py::cast(field, py::return_value_policy::reference_internal, self);
  else
    return py::cast(field);
}

// The fields as a Python dict in visit() order, nested configs as nested dicts.
template <class C>
py::dict configToDict(C& config) {
  py::dict d;
  config.visit([&](const char* key, auto& field, const char*) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (kIsEnumField<T> || std::is_constructible_v<FieldPtr, T*>) d[key] = fieldToPython(field);
    else d[key] = configToDict(field);
  });
  return d;
}

// Calls f(field) on the field named `key` of `config`; false if there is none.
template <class C, class F>
bool withField(C& config, const std::string& key, F&& f) {
  bool found = false;
  config.visit([&](const char* k, auto& field, const char*) {
    if (!found && key == k) {
      found = true;
      f(field);
    }
  });
  return found;
}

template <class C>
py::class_<C> bindConfig(py::handle scope, const char* name, const char* doc) {
  struct FieldInfo {
    std::string key, doc, default_repr;
  };
  std::vector<FieldInfo> infos;
  C defaults;
  defaults.visit([&](const char* key, auto& field, const char* field_doc) {
    using T = std::decay_t<decltype(field)>;
    std::string full_doc = field_doc;
    if constexpr (kIsEnumField<T>) {  // the names, as YAML's comments list them
      using E = typename EnumOf<T>::type;
      full_doc += " [" + enumNames(E{}).list(" | ") + "]";
    }
    infos.push_back({key, full_doc, py::repr(fieldToPython(field)).template cast<std::string>()});
  });
  std::string class_doc = std::string(doc) + "\n\nFields (default):\n";
  for (const auto& f : infos) class_doc += "  " + f.key + " = " + f.default_repr + ": " + f.doc + "\n";

  py::class_<C> cls(scope, name, class_doc.c_str());
  cls.def(py::init([](const py::kwargs& kwargs) { return configFromDict<C>(py::dict(kwargs), "keyword arguments"); }),
          "Defaults, overridden by keyword arguments (validated).");
  for (const auto& info : infos) {
    const std::string key = info.key;
    cls.def_property(
        key.c_str(),
        [key](py::object self) {
          py::object out;
          withField(self.cast<C&>(), key, [&](auto& field) { out = fieldToPython(field, self); });
          return out;
        },
        [key](C& self, py::object value) {
          withField(self, key, [&](auto& field) {
            using T = std::decay_t<decltype(field)>;
            if constexpr (std::is_enum_v<T>) {
              require(py::isinstance<py::str>(value), "'{}': expected a str, one of {}", key,
                      enumNames(T{}).list(", ", true));
              field = enumNames(T{}).parse(value.cast<std::string>());
            } else if constexpr (IsEnumVector<T>::value) {
              using E = typename T::value_type;
              require(py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value),
                      "'{}': expected a list of str, each one of {}", key, enumNames(E{}).list(", ", true));
              std::vector<std::string> names;
              for (const auto& item : py::reinterpret_borrow<py::sequence>(value)) {
                require(py::isinstance<py::str>(item), "'{}': expected a list of str, each one of {}", key,
                        enumNames(E{}).list(", ", true));
                names.push_back(item.cast<std::string>());
              }
              field = parseEnums<E>(names);
            } else {
              try {
                field = value.cast<T>();
              } catch (const py::cast_error&) {
                const std::string expected = py::str(py::cast(field).get_type().attr("__name__"));
                throw py::type_error(std::string(py::str(value.get_type().attr("__name__"))) + " given for '" + key +
                                     "': expected " + expected);
              }
            }
          });
        },
        (info.doc + " (default: " + info.default_repr + ")").c_str());
  }
  cls.def("__repr__", [name, infos](py::object self) {
    std::string s = std::string(name) + "(";
    for (std::size_t i = 0; i < infos.size(); ++i)
      s += (i ? ", " : "") + infos[i].key + "=" + std::string(py::repr(self.attr(infos[i].key.c_str())));
    return s + ")";
  });
  cls.def(
      "to_dict", [](C& self) { return configToDict(self); },
      "The fields as a dict (nested configs as nested dicts), as in the YAML file.");
  cls.def_static(
      "from_dict", [](const py::dict& d) { return configFromDict<C>(d, "from_dict"); }, py::arg("values"),
      "Defaults overridden by `values`; an unknown key or a wrong type raises tango.Error (a ValueError).");
  cls.def("to_yaml", [](C& self) { return configToYaml(self); }, "YAML text with the field docs as comments.");
  cls.def_static(
      "from_yaml",
      [](const std::string& text) {
        C config;
        loadYamlText(config, text, "from_yaml");
        return config;
      },
      py::arg("text"), "Defaults overridden by YAML text (validated).");
  cls.def("validate", [](const C& self) { self.validate(); }, "Raises tango.Error naming the first bad field.");
  cls.def("__eq__", [](C& self, C& other) { return toJson(fieldsOf(self)) == toJson(fieldsOf(other)); });
  cls.def("__copy__", [](const C& self) { return C(self); });
  cls.def("__deepcopy__", [](const C& self, py::dict) { return C(self); });
  return cls;
}

}  // namespace tango::py_bind
