// The one place that knows every back-end: adding one means a branch here.
#include "core/error.hpp"
#include "perception/classical/feature_matcher.hpp"
#include "perception/classical/geometric_traversability.hpp"
#include "perception/classical/graph_segmenter.hpp"
#include "perception/depth_source.hpp"
#include "perception/dnn/dnn_backends.hpp"
#include "perception/gt/gt_backends.hpp"
#include "perception/perception_config.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"

namespace tango::perception {

void PerceptionConfig::validate(const ConfigKey& key) const {
  requireOneOf(key("segmenter"), segmenter, {"gt", "classical", "dnn"});
  requireOneOf(key("matcher"), matcher, {"gt", "classical", "dnn"});
  requireOneOf(key("depth"), depth, {"sensor", "dnn"});
  requireOneOf(key("traversability"), traversability, {"gt", "geometric", "dnn"});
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
    return c;
  }
  if (name == "dnn") {
    c.segmenter = "dnn";
    c.matcher = "dnn";
    c.depth = "dnn";
    c.traversability = "dnn";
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
    return makeGeometricTraversability(config.classical.traversability, context.camera);
  if (config.traversability == "dnn") return makeClipTraversability(config.dnn.clip);
  fail("perception.traversability = '{}': back-end not built into this tango", config.traversability);
}

}  // namespace tango::perception
