#pragma once
// Where a config struct sits in the settings tree as the user writes it: validate() names
// its fields through the key it is given, so `--set tango.fallback.tau=-1` is reported as
// "tango.fallback.tau = -1: ..." whichever struct the check lives in.
//   void RoboHopConfig::validate(const ConfigKey& key) const {
//     require(tau >= 0, "{} = {}: expected >= 0", key("tau"), tau);
//   }
//   void TangoControllerConfig::validate(const ConfigKey& key) const { fallback.validate(key / "fallback"); }
// The loaders (core/config.hpp) validate from the root (an empty key), so the names are the
// dotted keys of that tree.
#include <string>
#include <string_view>

namespace tango {

class ConfigKey {
 public:
  ConfigKey() = default;  // the root of a tree
  explicit ConfigKey(std::string prefix) : prefix_(std::move(prefix)) {}

  // The full key of field `name` of this struct: "tango.fallback" + "tau" -> "tango.fallback.tau".
  std::string operator()(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  // The key of the nested struct `name`.
  ConfigKey operator/(std::string_view name) const { return ConfigKey((*this)(name)); }
  // This struct's own key ("" at the root), for checks that span several fields.
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
};

}  // namespace tango
