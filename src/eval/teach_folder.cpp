#include "eval/teach_folder.hpp"

#include "sim/dataset.hpp"

namespace tango::eval {

topomap::TeachRun loadTeachFolder(const std::filesystem::path& dir) {
  if (!topomap::isBenchmarkEpisodeFolder(dir)) return topomap::loadTeachRun(dir);
  const sim::EpisodeFolder folder = sim::loadEpisodeFolder(dir);
  topomap::TeachRun run;
  run.frames = folder.frames;
  run.camera = folder.episode.teach_camera;
  run.goal_instance_id = folder.episode.goal_instance_id;
  run.source = dir.string();
  return run;
}

}  // namespace tango::eval
