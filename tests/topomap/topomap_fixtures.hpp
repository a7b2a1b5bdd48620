#pragma once
// Shared fixtures of the topomap tests: a generated teach run and its gt map.
#include "perception/classical/feature_matcher.hpp"
#include "perception/gt/gt_backends.hpp"
#include "perception/perception_config.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/synthetic_teach_run.hpp"

namespace tango::topomap::test {

struct GtFixture {
  SyntheticTeachRun run;
  std::unique_ptr<perception::Segmenter> segmenter;
  std::unique_ptr<perception::SegmentMatcher> matcher;
  TopoMap map;
};

inline GtFixture makeGtFixture(int images = 40, std::uint64_t seed = 1, bool with_floor = false) {
  GtFixture f;
  SyntheticTeachConfig c;
  c.image_count = images;
  c.seed = seed;
  c.with_floor = with_floor;
  f.run = makeSyntheticTeachRun(c);
  f.segmenter = perception::makeGtSegmenter({}, {});
  f.matcher = perception::makeGtSegmentMatcher();
  MapMetadata meta;
  meta.camera.width = c.width;
  meta.camera.height = c.height;
  meta.goal_instance_id = f.run.goal_instance_id;
  f.map = buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, meta);
  return f;
}

// The same run mapped by appearance: gt segments (masks only matter) and the classical
// SIFT matcher, with VLAD place recognition trained on the map's images (classical preset).
inline GtFixture makeClassicalFixture(int images = 40, std::uint64_t seed = 1) {
  GtFixture f;
  SyntheticTeachConfig c;
  c.image_count = images;
  c.seed = seed;
  f.run = makeSyntheticTeachRun(c);
  f.segmenter = perception::makeGtSegmenter({}, {});
  MapMetadata meta;
  meta.perception = perception::perceptionPreset("classical");
  meta.perception.segmenter = perception::Backend::kGt;
  // The run's only texture is 6-pixel stripes, the same on every object, and the corners of
  // flat objects: at the default detect_scale (0.6) they blur to 3.6 pixels and too few
  // distinct keypoints remain. These tests are about the localiser, so SIFT sees full size.
  meta.perception.classical.matcher.detect_scale = 1.0;
  f.matcher = perception::makeFeatureMatcher(meta.perception.classical.matcher);
  meta.camera.width = c.width;
  meta.camera.height = c.height;
  meta.goal_instance_id = f.run.goal_instance_id;
  f.map = buildMap(f.run.frames, *f.segmenter, *f.matcher, {}, meta);
  return f;
}

}  // namespace tango::topomap::test
