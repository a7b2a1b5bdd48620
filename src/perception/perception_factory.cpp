// The one place that knows every back-end: adding one means a branch here.
#include "core/error.hpp"
#include "perception/classical/feature_matcher.hpp"
#include "perception/classical/geometric_traversability.hpp"
#include "perception/classical/graph_segmenter.hpp"
#include "perception/classical/vlad.hpp"
#include "perception/depth_source.hpp"
#include "perception/dnn/dnn_backends.hpp"
#include "perception/gt/gt_backends.hpp"
#include "perception/perception_config.hpp"
#include "perception/place_describer.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"

namespace tango::perception {
namespace {

// After a switch over every value of a back-end enum: only a bug (a cast integer) gets here.
[[noreturn]] void notABackend(const char* what, int value) {
  throw InternalError(fmt::format("{} = {}: not a back-end", what, value));
}

}  // namespace

const EnumNames<Backend>& enumNames(Backend) {
  static const EnumNames<Backend> k("perception back-end",
                                    {{Backend::kGt, "gt"}, {Backend::kClassical, "classical"}, {Backend::kDnn, "dnn"}});
  return k;
}

const EnumNames<DepthBackend>& enumNames(DepthBackend) {
  static const EnumNames<DepthBackend> k("depth back-end", {{DepthBackend::kSensor, "sensor"}, {DepthBackend::kDnn, "dnn"}});
  return k;
}

const EnumNames<TraversabilityBackend>& enumNames(TraversabilityBackend) {
  static const EnumNames<TraversabilityBackend> k("traversability back-end", {{TraversabilityBackend::kGt, "gt"},
                                                                              {TraversabilityBackend::kGeometric, "geometric"},
                                                                              {TraversabilityBackend::kDnn, "dnn"}});
  return k;
}

const EnumNames<PlaceBackend>& enumNames(PlaceBackend) {
  static const EnumNames<PlaceBackend> k(
      "place back-end", {{PlaceBackend::kNone, "none"}, {PlaceBackend::kVlad, "vlad"}, {PlaceBackend::kDnn, "dnn"}});
  return k;
}

void PerceptionConfig::validate(const ConfigKey& key) const {
  gt.validate(key / "gt");
  classical.validate(key / "classical");
  dnn.validate(key / "dnn");
}

PerceptionConfig perceptionPreset(Backend preset) {
  PerceptionConfig c;
  switch (preset) {
    case Backend::kGt:
      return c;
    case Backend::kClassical:
      c.segmenter = c.matcher = Backend::kClassical;
      c.depth = DepthBackend::kSensor;
      c.traversability = TraversabilityBackend::kGeometric;
      c.place = PlaceBackend::kVlad;
      return c;
    case Backend::kDnn:
      c.segmenter = c.matcher = Backend::kDnn;
      c.depth = DepthBackend::kDnn;
      c.traversability = TraversabilityBackend::kDnn;
      c.place = PlaceBackend::kVlad;  // over SuperPoint descriptors: no extra model needed
      return c;
  }
  notABackend("perception preset", static_cast<int>(preset));
}

PerceptionConfig perceptionPreset(const std::string& name) { return perceptionPreset(parseEnum<Backend>(name)); }

std::unique_ptr<Segmenter> makeSegmenter(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  switch (config.segmenter) {
    case Backend::kGt: return makeGtSegmenter(config.gt, context);
    case Backend::kClassical: return makeGraphSegmenter(config.classical.segmenter);
    case Backend::kDnn: return makeFastSamSegmenter(config.dnn.fastsam, {context.camera.width, context.camera.height});
  }
  notABackend("perception.segmenter", static_cast<int>(config.segmenter));
}

std::unique_ptr<SegmentMatcher> makeSegmentMatcher(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  switch (config.matcher) {
    case Backend::kGt: return makeGtSegmentMatcher();
    case Backend::kClassical: return makeFeatureMatcher(config.classical.matcher);
    case Backend::kDnn:
      return makeSuperPointLightGlue(config.dnn.superpoint, config.dnn.lightglue,
                                     {context.camera.width, context.camera.height});
  }
  notABackend("perception.matcher", static_cast<int>(config.matcher));
}

std::unique_ptr<DepthSource> makeDepthSource(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  switch (config.depth) {
    case DepthBackend::kSensor: return makeSensorDepth();
    case DepthBackend::kDnn: return makeDepthAnything(config.dnn.depth_anything, {context.camera.width, context.camera.height});
  }
  notABackend("perception.depth", static_cast<int>(config.depth));
}

std::unique_ptr<Traversability> makeTraversability(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  switch (config.traversability) {
    case TraversabilityBackend::kGt: return makeGtTraversability(context);
    case TraversabilityBackend::kGeometric:
      return makeGeometricTraversability(config.classical.traversability, context.camera, context.intrinsics);
    case TraversabilityBackend::kDnn: return makeClipTraversability(config.dnn.clip);
  }
  notABackend("perception.traversability", static_cast<int>(config.traversability));
}

bool placeRecognitionAvailable(const PerceptionConfig& config,
                               const std::vector<std::shared_ptr<const FrameFeatures>>& features) {
  if (config.place != PlaceBackend::kVlad) return config.place == PlaceBackend::kDnn;
  long rows = 0;
  for (const auto& f : features) {
    if (f == nullptr || f->localDescriptors() == nullptr) return false;
    rows += f->localDescriptors()->rows;
  }
  return rows >= config.classical.vlad.words;
}

cv::Mat trainPlaceVocabulary(const PerceptionConfig& config,
                             const std::vector<std::shared_ptr<const FrameFeatures>>& features) {
  config.validate();
  if (config.place != PlaceBackend::kVlad) return {};
  std::vector<cv::Mat> inputs;
  inputs.reserve(features.size());
  for (const auto& f : features) {
    require(f != nullptr && f->localDescriptors() != nullptr,
            "perception.place = vlad: the map's matcher features have no local descriptors");
    inputs.push_back(vladInput(*f->localDescriptors()));
  }
  return trainVladVocabulary(inputs, config.classical.vlad);
}

std::unique_ptr<PlaceDescriber> makePlaceDescriber(const PerceptionConfig& config, const PerceptionContext&,
                                                   const cv::Mat& vocabulary) {
  config.validate();
  if (config.place == PlaceBackend::kVlad) return makeVladDescriber(vocabulary);
  if (config.place == PlaceBackend::kDnn) return makeOnnxGlobalDescriber(config.dnn.global_descriptor);
  fail("perception.place = {}: no place recognition back-end to make", enumName(config.place));
}

}  // namespace tango::perception
