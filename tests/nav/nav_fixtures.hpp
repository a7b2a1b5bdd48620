#pragma once
// Shared fixtures of the nav tests: a generated teach run (topomap/synthetic_teach_run)
// with a floor, its gt map as a NavMap, the category table of its instances and a
// Navigator config that runs on it without a simulator.
#include <memory>

#include "nav/navigator.hpp"
#include "perception/gt/gt_backends.hpp"
#include "topomap/map_builder.hpp"
#include "topomap/synthetic_teach_run.hpp"

namespace tango::nav::test {

struct NavFixture {
  topomap::SyntheticTeachRun run;
  std::shared_ptr<const NavMap> map;
  InstanceCategories categories;  // 1 = floor, every object a chair
};

inline NavFixture makeNavFixture(int images = 20) {
  NavFixture f;
  topomap::SyntheticTeachConfig c;
  c.image_count = images;
  c.with_floor = true;
  f.run = topomap::makeSyntheticTeachRun(c);
  std::vector<std::pair<std::uint32_t, std::string>> table{{1, "floor"}};
  for (const auto& o : f.run.objects) table.emplace_back(o.id, "chair");
  f.categories = InstanceCategories(table);
  topomap::MapMetadata meta;
  meta.camera.width = c.width;
  meta.camera.height = c.height;
  meta.goal_instance_id = f.run.goal_instance_id;
  const auto segmenter = perception::makeGtSegmenter({}, {});
  const auto matcher = perception::makeGtSegmentMatcher();
  f.map = std::make_shared<const NavMap>(topomap::buildMap(f.run.frames, *segmenter, *matcher, {}, meta));
  return f;
}

// Topological goal source with gt perception on the synthetic camera; arrival at any
// depth of the synthetic scene (its objects stand 2-6 m away).
inline NavigatorConfig gtTopologicalConfig(const NavFixture& f) {
  NavigatorConfig c;
  c.goal_source = GoalSourceKind::kTopological;
  c.perception = perception::perceptionPreset("gt");
  c.camera = f.map->map().meta.camera;
  c.arrive_distance_m = 10.0;
  return c;
}

}  // namespace tango::nav::test
