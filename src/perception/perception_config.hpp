#pragma once
// Which back-end serves each perception component, and their settings. Back-ends:
//   segmenter:      gt | classical | dnn
//   matcher:        gt | classical | dnn
//   depth:          sensor | dnn
//   traversability: gt | geometric | dnn
//   place:          none | vlad | dnn   (place recognition, perception/place_describer.hpp)
#include <optional>
#include <string>

#include "core/camera.hpp"
#include "core/categories.hpp"
#include "core/config_key.hpp"
#include "perception/classical/classical_config.hpp"
#include "perception/dnn/dnn_config.hpp"
#include "perception/gt/gt_config.hpp"

namespace tango::perception {

struct PerceptionConfig {
  std::string segmenter = "gt";
  std::string matcher = "gt";
  std::string depth = "sensor";
  std::string traversability = "gt";
  std::string place = "none";  // the presets classical and dnn use vlad (over their matcher's descriptors)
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
    v("place", place, "none | vlad | dnn: place recognition over the whole map");
    v("gt", gt, "simulator ground-truth back-ends");
    v("classical", classical, "weight-free back-ends (graph segmentation, SIFT/ORB, ground plane)");
    v("dnn", dnn, "ONNX foundation-model back-ends (docs/models.md)");
  }
};

// What back-ends may need beyond their config: the camera, its intrinsics when they are
// not the camera's square-pixel ones (a robot's calibration), and for gt back-ends the
// instance id → category table (the simulator scene's, eval::World::categories).
struct PerceptionContext {
  CameraConfig camera;
  const InstanceCategories* categories = nullptr;  // not owned; outlives the back-ends made
  std::optional<Intrinsics> intrinsics = std::nullopt;  // of camera.width × camera.height frames
};

// Presets (edit a config, docs/architecture.md §3): "gt", "classical", "dnn" as in --perception.
PerceptionConfig perceptionPreset(const std::string& name);

}  // namespace tango::perception
