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

void PerceptionConfig::validate(const ConfigKey& key) const {
  requireOneOf(key("segmenter"), segmenter, {"gt", "classical", "dnn"});
  requireOneOf(key("matcher"), matcher, {"gt", "classical", "dnn"});
  requireOneOf(key("depth"), depth, {"sensor", "dnn"});
  requireOneOf(key("traversability"), traversability, {"gt", "geometric", "dnn"});
  requireOneOf(key("place"), place, {"none", "vlad", "dnn"});
  gt.validate(key / "gt");
  classical.validate(key / "classical");
  dnn.validate(key / "dnn");
}

PerceptionConfig perceptionPreset(const std::string& name) {
  PerceptionConfig c;
  if (name == "gt") return c;
  if (name == "classical") {
    c.segmenter = "classical";
    c.matcher = "classical";
    c.depth = "sensor";
    c.traversability = "geometric";
    c.place = "vlad";
    return c;
  }
  if (name == "dnn") {
    c.segmenter = "dnn";
    c.matcher = "dnn";
    c.depth = "dnn";
    c.traversability = "dnn";
    c.place = "vlad";  // over SuperPoint descriptors: no extra model needed
    return c;
  }
  fail("perception preset '{}': expected gt, classical or dnn", name);
}

std::unique_ptr<Segmenter> makeSegmenter(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  if (config.segmenter == "gt") return makeGtSegmenter(config.gt, context);
  if (config.segmenter == "classical") return makeGraphSegmenter(config.classical.segmenter);
  if (config.segmenter == "dnn")
    return makeFastSamSegmenter(config.dnn.fastsam, {context.camera.width, context.camera.height});
  fail("perception.segmenter = '{}': back-end not built into this tango", config.segmenter);
}

std::unique_ptr<SegmentMatcher> makeSegmentMatcher(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  if (config.matcher == "gt") return makeGtSegmentMatcher();
  if (config.matcher == "classical") return makeFeatureMatcher(config.classical.matcher);
  if (config.matcher == "dnn")
    return makeSuperPointLightGlue(config.dnn.superpoint, config.dnn.lightglue,
                                   {context.camera.width, context.camera.height});
  fail("perception.matcher = '{}': back-end not built into this tango", config.matcher);
}

std::unique_ptr<DepthSource> makeDepthSource(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  if (config.depth == "sensor") return makeSensorDepth();
  if (config.depth == "dnn")
    return makeDepthAnything(config.dnn.depth_anything, {context.camera.width, context.camera.height});
  fail("perception.depth = '{}': back-end not built into this tango", config.depth);
}

std::unique_ptr<Traversability> makeTraversability(const PerceptionConfig& config, const PerceptionContext& context) {
  config.validate();
  if (config.traversability == "gt") return makeGtTraversability(context);
  if (config.traversability == "geometric")
    return makeGeometricTraversability(config.classical.traversability, context.camera, context.intrinsics);
  if (config.traversability == "dnn") return makeClipTraversability(config.dnn.clip);
  fail("perception.traversability = '{}': back-end not built into this tango", config.traversability);
}

bool placeRecognitionAvailable(const PerceptionConfig& config,
                               const std::vector<std::shared_ptr<const FrameFeatures>>& features) {
  if (config.place != "vlad") return config.place == "dnn";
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
  if (config.place != "vlad") return {};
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
  if (config.place == "vlad") return makeVladDescriber(vocabulary);
  if (config.place == "dnn") return makeOnnxGlobalDescriber(config.dnn.global_descriptor);
  fail("perception.place = '{}': no place recognition back-end to make", config.place);
}

}  // namespace tango::perception
