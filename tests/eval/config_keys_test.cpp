// Every settings tree names a rejected value by its full dotted key, as the user writes it
// in --set or YAML, also for fields of nested structs (`tango.fallback.tau`, not `robohop.tau`).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "core/config.hpp"
#include "eval/eval_config.hpp"
#include "nav/nav_config.hpp"
#include "perception/perception_config.hpp"
#include "sim/dataset_maker.hpp"
#include "test_util.hpp"
#include "topomap/map_builder.hpp"

namespace tango {
namespace {

// Full dotted keys of the numeric leaves, with the values to try on each: NaN and huge
// numbers of both signs, which every range check rejects and some fields accept.
void numericLeaves(const FieldList& fields, const std::string& prefix,
                   std::vector<std::pair<std::string, std::vector<std::string>>>& out) {
  for (const auto& e : fields.entries) {
    const std::string key = prefix.empty() ? e.key : prefix + "." + e.key;
    if (e.child) {
      numericLeaves(*e.child, key, out);
      continue;
    }
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) out.push_back({key, {".nan", "-1e12", "1e12"}});
          if constexpr (std::is_same_v<T, int>) out.push_back({key, {"-1000000000", "1000000000"}});
        },
        e.ptr);
  }
}

struct TreeReport {
  int rejected = 0;         // (key, value) pairs validation refused
  int nested_rejected = 0;  // of them, keys inside a nested struct
  std::vector<std::string> misnamed;
};

// Applies every bad value to a fresh default tree through the --set path.
template <class C>
TreeReport checkTree() {
  C probe;
  std::vector<std::pair<std::string, std::vector<std::string>>> leaves;
  numericLeaves(fieldsOf(probe), "", leaves);
  TreeReport report;
  for (const auto& leaf : leaves)
    for (const auto& value : leaf.second) {
      const std::string& key = leaf.first;  // not a structured binding: clang 14 cannot capture those
      C config;
      const std::string message = test::errorMessage([&] { applyOverrides(config, {key + "=" + value}); });
      if (message == "no error") continue;
      ++report.rejected;
      if (key.find('.') != std::string::npos) ++report.nested_rejected;
      // The key must appear whole, not as the tail of another ("x.tau" in "y.x.tau").
      const auto at = message.find(key);
      if (at == std::string::npos || (at > 0 && message[at - 1] == '.'))
        report.misnamed.push_back(key + "=" + value + " -> " + message);
    }
  return report;
}

void expectWellNamed(const TreeReport& r, const char* tree) {
  EXPECT_GT(r.nested_rejected, 0) << tree << ": no nested field rejected a bad value";
  for (const auto& m : r.misnamed) ADD_FAILURE() << tree << ": " << m;
}

TEST(ConfigKeys, EvalTreeNamesTheFullKey) { expectWellNamed(checkTree<eval::EvalConfig>(), "eval"); }
TEST(ConfigKeys, DatasetTreeNamesTheFullKey) { expectWellNamed(checkTree<sim::DatasetConfig>(), "dataset"); }
TEST(ConfigKeys, PerceptionTreeNamesTheFullKey) {
  expectWellNamed(checkTree<perception::PerceptionConfig>(), "perception");
}
TEST(ConfigKeys, ControllerTreeNamesTheFullKey) {
  expectWellNamed(checkTree<control::TangoControllerConfig>(), "controller");
}

TEST(ConfigKeys, NavigatorTreeNamesTheFullKey) {
  expectWellNamed(checkTree<nav::NavigatorConfig>(), "navigator");
}

TEST(ConfigKeys, MapBuildTreeNamesTheFullKey) {
  const TreeReport r = checkTree<topomap::MapBuildConfig>();
  EXPECT_GT(r.rejected, 0);  // no nested struct: window is the one checked field
  for (const auto& m : r.misnamed) ADD_FAILURE() << m;
}

// The case, and one per nesting depth, spelled out.
template <class C>
void expectOverrideError(const std::string& assignment, const std::string& expected) {
  C config;
  const std::string message = test::errorMessage([&] { applyOverrides(config, {assignment}); });
  EXPECT_NE(message.find(expected), std::string::npos) << assignment << " -> " << message;
}

TEST(ConfigKeys, NamesTheKeyAsWritten) {
  expectOverrideError<eval::EvalConfig>("tango.fallback.tau=-1", "tango.fallback.tau = -1: expected in [0, 100]");
  expectOverrideError<eval::EvalConfig>("robohop.tau=-1", "robohop.tau = -1");
  expectOverrideError<eval::EvalConfig>("tango.bev.cell_size_m=0", "tango.bev.cell_size_m = 0");
  expectOverrideError<eval::EvalConfig>("perception.dnn.fastsam.imgsz=33", "perception.dnn.fastsam.imgsz = 33");
  expectOverrideError<eval::EvalConfig>("topological.localizer.reloc_rad_max=1",
                                        "topological.localizer.reloc_rad_max = 1: expected >= "
                                        "topological.localizer.loc_radius");
  expectOverrideError<sim::DatasetConfig>("navmesh.cell_size_m=0", "navmesh.cell_size_m = 0");
  // Standalone, a struct names its fields from its own root.
  control::RoboHopConfig robohop;
  robohop.tau = -1;
  EXPECT_EQ(test::errorMessage([&] { robohop.validate(); }), "tau = -1: expected in [0, 100]");
}

}  // namespace
}  // namespace tango
