#include "core/config.hpp"

#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/suggest.hpp"

namespace tango {

const FieldList::Entry* FieldList::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  require(in.good(), "cannot read '{}': file missing or unreadable", path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

std::string joinKey(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

template <class T>
T convertScalar(const YAML::Node& node, const std::string& key, const std::string& origin,
                const char* expected) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail("{}: '{}' = '{}': expected {}", origin, key, YAML::Dump(node), expected);
  }
}

void setFromYaml(const FieldPtr& ptr, const YAML::Node& node, const std::string& key,
                 const std::string& origin) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          *p = convertScalar<bool>(node, key, origin, "true or false");
        } else if constexpr (std::is_same_v<T, int>) {
          *p = convertScalar<int>(node, key, origin, "an integer");
        } else if constexpr (std::is_same_v<T, double>) {
          *p = convertScalar<double>(node, key, origin, "a number");
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          *p = convertScalar<std::uint64_t>(node, key, origin, "a non-negative integer");
        } else if constexpr (std::is_same_v<T, std::string>) {
          require(node.IsScalar(), "{}: '{}': expected a string", origin, key);
          *p = node.as<std::string>();
        } else {
          using Elem = typename T::value_type;
          require(node.IsSequence(), "{}: '{}': expected a list", origin, key);
          T values;
          for (const auto& item : node) values.push_back(convertScalar<Elem>(item, key, origin, "a list element"));
          *p = std::move(values);
        }
      },
      ptr);
}

void applyNode(const FieldList& fields, const YAML::Node& node, const std::string& prefix,
               const std::string& origin) {
  if (!node || node.IsNull()) return;
  require(node.IsMap(), "{}: '{}': expected a mapping of keys", origin, prefix.empty() ? "<root>" : prefix);
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = joinKey(prefix, key);
    const FieldList::Entry* entry = fields.find(key);
    if (entry == nullptr) {
      std::vector<std::string> keys;
      for (const auto& e : fields.entries) keys.push_back(e.key);
      fail("{}: unknown key '{}'{} (known keys here: {})", origin, full, core::didYouMean(key, keys),
           fmt::join(keys, ", "));
    }
    if (entry->child)
      applyNode(*entry->child, kv.second, full, origin);
    else
      setFromYaml(entry->ptr, kv.second, full, origin);
  }
}

void emitYaml(const FieldList& fields, YAML::Emitter& out) {
  out << YAML::BeginMap;
  // Each key's doc string trails its value ("key: value  # doc"); for a nested struct
  // it trails the key.
  for (const auto& e : fields.entries) {
    out << YAML::Key << e.key;
    if (e.child) {
      if (!e.doc.empty()) out << YAML::Comment(e.doc);
      out << YAML::Value;
      emitYaml(*e.child, out);
      continue;
    }
    out << YAML::Value;
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, std::vector<std::string>> || std::is_same_v<T, std::vector<double>> ||
                        std::is_same_v<T, std::vector<int>>) {
            out << YAML::Flow << YAML::BeginSeq;
            for (const auto& x : *p) out << x;
            out << YAML::EndSeq;
          } else if constexpr (std::is_same_v<T, double>) {
            // Shortest text that reads back to the same double (fmt), YAML spellings for non-finite.
            out << (std::isnan(*p) ? std::string(".nan")
                    : std::isinf(*p) ? std::string(*p > 0 ? ".inf" : "-.inf")
                                     : fmt::format("{}", *p));
          } else {
            out << *p;
          }
        },
        e.ptr);
    if (!e.doc.empty()) out << YAML::Comment(e.doc);
  }
  out << YAML::EndMap;
}

}  // namespace

void applyYaml(const FieldList& fields, const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail("{}: not valid YAML: {}", origin, e.what());
  }
  applyNode(fields, root, "", origin);
}

void applyOverride(const FieldList& fields, const std::string& assignment) {
  const auto eq = assignment.find('=');
  require(eq != std::string::npos && eq > 0, "override '{}': expected key=value", assignment);
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  // Turn "a.b.c=v" into nested YAML so one code path does the checking.
  std::string yaml;
  std::string indent;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    require(!part.empty(), "override '{}': empty key component", assignment);
    if (dot == std::string::npos) {
      yaml += indent + part + ": " + (value.empty() ? "''" : value) + "\n";
      break;
    }
    yaml += indent + part + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  applyYaml(fields, yaml, "override '" + assignment + "'");
}

std::string toYaml(const FieldList& fields) {
  YAML::Emitter out;
  emitYaml(fields, out);
  return std::string(out.c_str()) + "\n";
}

nlohmann::json toJson(const FieldList& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& e : fields.entries) {
    if (e.child) {
      j[e.key] = toJson(*e.child);
      continue;
    }
    std::visit([&](auto* p) { j[e.key] = *p; }, e.ptr);
  }
  return j;
}

void applyJson(const FieldList& fields, const nlohmann::json& json, const std::string& origin) {
  // JSON is a subset of YAML: reuse the YAML path and its checks.
  applyYaml(fields, json.dump(), origin);
}

}  // namespace tango
