#include "eval/setup_check.hpp"

#include <algorithm>
#include <fstream>

#include "core/error.hpp"
#include "perception/depth_source.hpp"
#include "perception/segment_matcher.hpp"
#include "perception/segmenter.hpp"
#include "perception/traversability.hpp"

namespace fs = std::filesystem;

namespace tango::eval {
namespace {

void requireReadableFile(const std::string& path, const std::string& what, const std::string& scene) {
  if (path.empty()) return;  // optional part (e.g. an HM3D scene without a semantic table)
  require(fs::is_regular_file(path), "{}: {} '{}' is missing: expected a readable file (check --scenes-root)",
          scene, what, path);
  require(std::ifstream(path, std::ios::binary).good(), "{}: {} '{}' cannot be read", scene, what, path);
}

void checkSceneFiles(const sim::SceneRef& scene) {
  if (scene.kind == sim::SceneRef::Kind::kHouse) return;  // regenerated from its seed
  const std::string name = scene.describe();
  requireReadableFile(scene.mesh_path, "mesh", name);
  requireReadableFile(scene.semantic_mesh_path, "semantic mesh", name);
  requireReadableFile(scene.semantic_table_path, "semantic table", name);
}

// Builds the no-gt back-ends that load files (the gt ones need a scene, and cannot fail
// on a file). Their constructors read and check the models.
void checkPerception(const EvalConfig& config, const sim::Episode& episode) {
  const perception::PerceptionConfig& p = config.perception;
  const perception::PerceptionContext robot{episode.robot_camera, nullptr};
  const perception::PerceptionContext teach{episode.teach_camera, nullptr};
  try {
    if (p.segmenter != perception::Backend::kGt) perception::makeSegmenter(p, teach);
    if (p.matcher != perception::Backend::kGt) perception::makeSegmentMatcher(p, teach);
    if (p.depth != perception::DepthBackend::kSensor) perception::makeDepthSource(p, robot);
    if (p.traversability != perception::TraversabilityBackend::kGt) perception::makeTraversability(p, robot);
  } catch (const Error& e) {
    fail("no-gt perception (--perception {}) cannot be set up: {}", enumName(config.perception_preset), e.what());
  }
}

}  // namespace

void checkEvalSetup(const EvalConfig& config, const fs::path& dataset_dir, const sim::DatasetIndex& index,
                    const RunSelection& selection) {
  config.validate();
  selection.requireKnown(index.episodes);
  for (const auto& id : config.record_ids)
    require(std::find(index.episodes.begin(), index.episodes.end(), id) != index.episodes.end(),
            "--record: '{}' is not an episode of the dataset (see its dataset.json)", id);
  const fs::path scenes_root = sim::datasetScenesRoot(dataset_dir, index, config.scenes_root);
  const bool no_gt = std::find(config.goal_sources.begin(), config.goal_sources.end(),
                               nav::GoalSourceKind::kTopological) != config.goal_sources.end();
  bool perception_checked = false;
  for (const auto& name : index.episodes) {
    if (!selection.wants(name)) continue;
    const sim::Episode episode = sim::loadDatasetEpisode(dataset_dir, name, scenes_root);
    checkSceneFiles(episode.scene);
    if (no_gt && !perception_checked) {
      checkPerception(config, episode);
      perception_checked = true;
    }
  }
}

}  // namespace tango::eval
