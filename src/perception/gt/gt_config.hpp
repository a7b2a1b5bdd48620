#pragma once
// Settings of the simulator ground-truth perception back-ends.
#include <string>
#include <vector>

#include "core/config_key.hpp"

namespace tango::perception {

struct GtConfig {
  // Instances smaller than this fraction of the image are not segments (docs/reference.md §10.1:
  // ceil(0.001·H·W) = 77 px at 320×240).
  double min_area_fraction = 0.001;
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("min_area_fraction", min_area_fraction, "smallest instance kept, fraction of the image");
  }
};

}  // namespace tango::perception
