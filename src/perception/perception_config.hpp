#pragma once
// Which back-end serves each perception component, and their settings. Back-ends:
//   segmenter:      gt | classical | dnn
//   matcher:        gt | classical | dnn
//   depth:          sensor | dnn
//   traversability: gt | geometric | dnn
#include <string>

#include "core/camera.hpp"
#include "core/config_key.hpp"
#include "perception/classical/classical_config.hpp"
#include "perception/dnn/dnn_config.hpp"
#include "perception/gt/gt_config.hpp"

namespace tango::sim {
struct Scene;
}

namespace tango::perception {

struct PerceptionConfig {
  std::string segmenter = "gt";
  std::string matcher = "gt";
  std::string depth = "sensor";
  std::string traversability = "gt";
  GtConfig gt;
  ClassicalConfig classical;
  DnnConfig dnn;

  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("segmenter", segmenter, "gt | classical | dnn");
    v("matcher", matcher, "gt | classical | dnn");
    v("depth", depth, "sensor | dnn");
    v("traversability", traversability, "gt | geometric | dnn");
    v("gt", gt, "simulator ground-truth back-ends");
    v("classical", classical, "weight-free back-ends (graph segmentation, SIFT/ORB, ground plane)");
    v("dnn", dnn, "ONNX foundation-model back-ends (docs/models.md)");
  }
};

// What back-ends may need beyond their config: the camera, and for gt back-ends the
// simulator scene (instance id → category).
struct PerceptionContext {
  CameraConfig camera;
  const sim::Scene* scene = nullptr;
};

// Presets (edit a config, docs/architecture.md §3): "gt", "classical", "dnn" as in --perception.
PerceptionConfig perceptionPreset(const std::string& name);

}  // namespace tango::perception
