#pragma once
// Image → segments. Back-ends: gt/ (simulator instance ids), classical/, dnn/.
#include <memory>

#include "core/observation.hpp"
#include "perception/segments.hpp"

namespace tango::perception {

struct PerceptionConfig;
struct PerceptionContext;

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  // Segments in area-descending order; tango::Error on malformed input.
  virtual Segments segment(const Observation& obs) const = 0;
};

// Switches on config.segmenter ("gt", "classical", "dnn"); tango::Error on unknown kinds.
std::unique_ptr<Segmenter> makeSegmenter(const PerceptionConfig& config, const PerceptionContext& context);

}  // namespace tango::perception
