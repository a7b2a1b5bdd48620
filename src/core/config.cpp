#include "core/config.hpp"

#include <yaml-cpp/eventhandler.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/suggest.hpp"

namespace tango {

const FieldList::Entry* FieldList::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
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
        } else if constexpr (std::is_same_v<T, EnumFieldRef>) {
          std::vector<std::string> names;
          if (p->is_list) {
            require(node.IsSequence(), "{}: '{}': expected a list of names, each one of {}", origin, key, p->allowed);
            for (const auto& item : node) {
              require(item.IsScalar(), "{}: '{}': expected a list of names, each one of {}", origin, key, p->allowed);
              names.push_back(item.as<std::string>());
            }
          } else {
            require(node.IsScalar(), "{}: '{}': expected one of {}", origin, key, p->allowed);
            names.push_back(node.as<std::string>());
          }
          if (const std::string* bad = p->set(names))
            fail("{}: '{}' = '{}': expected one of {}", origin, key, *bad, p->allowed);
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

// The entry `key` of `fields`; tango::Error naming the known keys if there is none.
const FieldList::Entry& findEntry(const FieldList& fields, const std::string& key, const std::string& full,
                                  const std::string& origin) {
  if (const FieldList::Entry* entry = fields.find(key)) return *entry;
  std::vector<std::string> keys;
  for (const auto& e : fields.entries) keys.push_back(e.key);
  fail("{}: unknown key '{}'{} (known keys here: {})", origin, full, core::didYouMean(key, keys), fmt::join(keys, ", "));
}

void applyNode(const FieldList& fields, const YAML::Node& node, const std::string& prefix,
               const std::string& origin);

void applyEntry(const FieldList::Entry& entry, const YAML::Node& value, const std::string& full,
                const std::string& origin) {
  if (entry.child)
    applyNode(*entry.child, value, full, origin);
  else
    setFromYaml(entry.ptr, value, full, origin);
}

void applyNode(const FieldList& fields, const YAML::Node& node, const std::string& prefix,
               const std::string& origin) {
  if (!node || node.IsNull()) return;
  require(node.IsMap(), "{}: '{}': expected a mapping of keys", origin, prefix.empty() ? "<root>" : prefix);
  for (const auto& kv : node) {
    require(kv.first.IsScalar(), "{}: a key under '{}' is a {}: expected a name", origin,
            prefix.empty() ? "<root>" : prefix, kv.first.IsMap() ? "mapping" : "list");
    const std::string key = kv.first.as<std::string>();
    const std::string full = joinKey(prefix, key);
    applyEntry(findEntry(fields, key, full, origin), kv.second, full, origin);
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
    std::string doc = e.doc;
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, std::vector<std::string>> || std::is_same_v<T, std::vector<double>> ||
                        std::is_same_v<T, std::vector<int>>) {
            out << YAML::Flow << YAML::BeginSeq;
            for (const auto& x : *p) out << x;
            out << YAML::EndSeq;
          } else if constexpr (std::is_same_v<T, EnumFieldRef>) {
            doc += (doc.empty() ? "" : " ") + ("[" + p->choices + "]");  // the names, from the one table
            const std::vector<std::string> names = p->get();
            if (p->is_list) {
              out << YAML::Flow << YAML::BeginSeq;
              for (const auto& n : names) out << n;
              out << YAML::EndSeq;
            } else {
              out << names.at(0);
            }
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
    if (!doc.empty()) out << YAML::Comment(doc);
  }
  out << YAML::EndMap;
}

}  // namespace

namespace {

// Ignores every event: only used to count documents.
struct DocumentCounter : YAML::EventHandler {
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The one YAML document of `text` (a null node for none); a second document ("---") is
// an error, not silently ignored. Not YAML::LoadAll: on a stray ',', ']' or '}' yaml-cpp
// 0.7 reports a new empty document forever (and grows until memory runs out), so the
// documents are counted here up to two.
YAML::Node loadOneDocument(const std::string& text, const std::string& origin, const char* what) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    const bool first = parser.HandleNextDocument(counter);
    require(!first || !parser.HandleNextDocument(counter),
            "{}: {} holds more than one YAML document (a '---', or a stray ',', ']' or '}}'): expected one", origin,
            what);
    return first ? YAML::Load(text) : YAML::Node();
  } catch (const YAML::Exception& e) {
    fail("{}: {} is not valid YAML: {}", origin, what, e.what());
  }
}

}  // namespace

void applyYaml(const FieldList& fields, const std::string& yaml_text, const std::string& origin) {
  applyNode(fields, loadOneDocument(yaml_text, origin, "the text"), "", origin);
}

void applyOverride(const FieldList& fields, const std::string& assignment) {
  // Messages quote at most 200 characters of a (possibly huge) argument.
  const std::string shown = assignment.size() > 200 ? assignment.substr(0, 200) + "..." : assignment;
  const std::string origin = "override '" + shown + "'";
  const auto eq = assignment.find('=');
  require(eq != std::string::npos && eq > 0, "{}: expected key=value", origin);
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  // The value is parsed on its own, as one YAML node, and set on the one field the key
  // names: it is never pasted into YAML text, so a newline or "key: value" inside it
  // cannot set another key.
  const YAML::Node node = value.empty() ? YAML::Node(std::string()) : loadOneDocument(value, origin, "the value");
  const FieldList* list = &fields;
  std::string full;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    require(!part.empty(), "{}: empty key component", origin);
    full = joinKey(full, part);
    const FieldList::Entry& entry = findEntry(*list, part, full, origin);
    if (dot == std::string::npos) {
      applyEntry(entry, node, full, origin);
      return;
    }
    require(entry.child != nullptr, "{}: '{}' is a value, not a group of keys", origin, full);
    list = entry.child.get();
    start = dot + 1;
  }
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
    std::visit(
        [&](auto* p) {
          if constexpr (std::is_same_v<std::remove_pointer_t<decltype(p)>, EnumFieldRef>) {
            const std::vector<std::string> names = p->get();
            j[e.key] = p->is_list ? nlohmann::json(names) : nlohmann::json(names.at(0));
          } else {
            j[e.key] = *p;
          }
        },
        e.ptr);
  }
  return j;
}

void applyJson(const FieldList& fields, const nlohmann::json& json, const std::string& origin) {
  // JSON is a subset of YAML: reuse the YAML path and its checks.
  applyYaml(fields, json.dump(), origin);
}

}  // namespace tango
