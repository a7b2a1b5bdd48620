#pragma once
// Which back-end serves each perception component, and their settings.
#include <optional>
#include <string>

#include "core/camera.hpp"
#include "core/categories.hpp"
#include "core/config_key.hpp"
#include "core/enum_names.hpp"
#include "perception/classical/classical_config.hpp"
#include "perception/dnn/dnn_config.hpp"
#include "perception/gt/gt_config.hpp"

namespace tango::perception {

// Segmenter and matcher back-ends, and the presets that set every component.
enum class Backend {
  kGt,         // simulator ground truth (instance masks and ids)
  kClassical,  // no learned weights: graph segmentation, SIFT/ORB, ground plane
  kDnn,        // ONNX foundation models
};
enum class DepthBackend { kSensor, kDnn };                         // the depth camera | a depth network
enum class TraversabilityBackend { kGt, kGeometric, kDnn };        // categories | ground plane | CLIP
enum class PlaceBackend { kNone, kVlad, kDnn };                    // place recognition (place_describer.hpp)
const EnumNames<Backend>& enumNames(Backend);
const EnumNames<DepthBackend>& enumNames(DepthBackend);
const EnumNames<TraversabilityBackend>& enumNames(TraversabilityBackend);
const EnumNames<PlaceBackend>& enumNames(PlaceBackend);

struct PerceptionConfig {
  Backend segmenter = Backend::kGt;
  Backend matcher = Backend::kGt;
  DepthBackend depth = DepthBackend::kSensor;
  TraversabilityBackend traversability = TraversabilityBackend::kGt;
  PlaceBackend place = PlaceBackend::kNone;  // the presets classical and dnn use vlad (over their matcher's descriptors)
  GtConfig gt;
  ClassicalConfig classical;
  DnnConfig dnn;

  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("segmenter", segmenter, "image segmentation");
    v("matcher", matcher, "segment matching between images");
    v("depth", depth, "metric depth");
    v("traversability", traversability, "which segments are floor");
    v("place", place, "place recognition over the whole map");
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

// Presets (edit a config, docs/architecture.md §3), as in --perception: every component
// on that back-end (depth: the sensor for classical; place: vlad for classical and dnn).
PerceptionConfig perceptionPreset(Backend preset);
PerceptionConfig perceptionPreset(const std::string& name);  // by its name in enumNames(Backend)

}  // namespace tango::perception
