#include "topomap/map_settings.hpp"

#include "core/config.hpp"

namespace tango::topomap {

MapSettings loadMapSettings(perception::Backend preset, const std::string& path,
                            const std::vector<std::string>& overrides) {
  MapSettings settings;
  settings.perception = perception::perceptionPreset(preset);
  applyFileAndOverrides(settings, path, overrides);
  return settings;
}

}  // namespace tango::topomap
