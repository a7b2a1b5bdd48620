#pragma once
// The map side of navigation, held once per map: the loaded TopoMap, the matcher of the
// back-end that built it, and what localisation precomputes for that matcher (the map
// images' features and the place-recognition index; made on first use, then reused by
// every goal, reset and episode). Shared (read-only) by any
// number of Navigators; thread-safe.
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "perception/segment_matcher.hpp"
#include "topomap/localizer.hpp"
#include "topomap/topo_map.hpp"

namespace tango::nav {

class NavMap {
 public:
  // The matcher is made from the map's metadata (perception back-ends, teach camera).
  // tango::Error if the map is invalid or its matcher cannot be made.
  explicit NavMap(topomap::TopoMap map);
  // With the matcher the map was built with (saves loading a model twice).
  NavMap(topomap::TopoMap map, std::unique_ptr<perception::SegmentMatcher> matcher);

  static std::shared_ptr<const NavMap> load(const std::filesystem::path& dir);

  const topomap::TopoMap& map() const { return map_; }
  const perception::SegmentMatcher& matcher() const { return *matcher_; }
  // prepareLocalization(map, matcher), computed once.
  const topomap::MapLocalizationData& localization() const;
  const std::vector<std::shared_ptr<const perception::FrameFeatures>>& features() const {
    return localization().features;
  }

 private:
  topomap::TopoMap map_;
  std::unique_ptr<perception::SegmentMatcher> matcher_;
  mutable std::once_flag localization_once_;
  mutable topomap::MapLocalizationData localization_;
};

}  // namespace tango::nav
