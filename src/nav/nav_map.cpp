#include "nav/nav_map.hpp"

#include "core/error.hpp"
#include "topomap/map_io.hpp"

namespace tango::nav {

NavMap::NavMap(topomap::TopoMap map)
    : NavMap(std::move(map), std::unique_ptr<perception::SegmentMatcher>()) {}

NavMap::NavMap(topomap::TopoMap map, std::unique_ptr<perception::SegmentMatcher> matcher)
    : map_(std::move(map)), matcher_(std::move(matcher)) {
  map_.validate();
  require(map_.imageCount() > 0, "navigation map: no teach images");
  if (!matcher_) matcher_ = perception::makeSegmentMatcher(map_.meta.perception, {map_.meta.camera, nullptr, {}});
}

std::shared_ptr<const NavMap> NavMap::load(const std::filesystem::path& dir) {
  return std::make_shared<const NavMap>(topomap::loadMap(dir));
}

const topomap::MapLocalizationData& NavMap::localization() const {
  std::call_once(localization_once_, [this] { localization_ = topomap::prepareLocalization(map_, *matcher_); });
  return localization_;
}

}  // namespace tango::nav
