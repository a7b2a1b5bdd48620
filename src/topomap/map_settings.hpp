#pragma once
// What `tango map build` runs with: the perception back-ends that segment and match the
// teach images and the map build settings, from a preset, a YAML file and overrides (one
// field list, core/config.hpp).
#include <string>
#include <vector>

#include "perception/perception_config.hpp"
#include "topomap/map_builder.hpp"

namespace tango::topomap {

struct MapSettings {
  perception::PerceptionConfig perception;  // after the preset
  MapBuildConfig map;
  void validate(const ConfigKey& key = {}) const {
    perception.validate(key / "perception");
    map.validate(key / "map");
  }
  template <class V>
  void visit(V&& v) {
    v("perception", perception, "back-ends that segment and match the teach images (edits the preset)");
    v("map", map, "map building (docs/reference.md §7)");
  }
};

// The preset, then `path` (YAML, empty = none), then `overrides` ("key=value").
// tango::Error naming the bad key or value.
MapSettings loadMapSettings(perception::Backend preset, const std::string& path,
                            const std::vector<std::string>& overrides);

}  // namespace tango::topomap
