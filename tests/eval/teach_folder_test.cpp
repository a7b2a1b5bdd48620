#include "eval/teach_folder.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/dataset.hpp"
#include "sim/dataset_maker.hpp"
#include "test_util.hpp"
#include "topomap/synthetic_teach_run.hpp"

namespace tango::eval {
namespace {
namespace fs = std::filesystem;

TEST(TeachFolder, ReadsBenchmarkEpisodesAndPlainFolders) {
  const fs::path root = test::tempDir("teach_folder");
  sim::DatasetConfig c;  // one small episode: the simulator's own folder format
  c.houses = 1;
  c.episodes_per_house = 1;
  c.seed = 5;
  c.episode.teach_camera.width = 96;
  c.episode.teach_camera.height = 72;
  const sim::DatasetIndex index = sim::makeDataset(root / "dataset", c);
  const fs::path episode_dir = root / "dataset" / index.episodes.at(0);
  const topomap::TeachRun run = loadTeachFolder(episode_dir);
  const sim::Episode episode = sim::loadEpisode(episode_dir);
  EXPECT_EQ(run.frames.size(), episode.teach_poses.size());
  EXPECT_EQ(run.camera.width, 96);
  EXPECT_EQ(run.goal_instance_id, episode.goal_instance_id);
  // The robot side refuses the simulator's folders with a message saying who reads them.
  try {
    topomap::loadTeachRun(episode_dir);
    FAIL() << "expected tango::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("benchmark episode folder"), std::string::npos) << e.what();
  }
  // A plain teach folder goes to topomap's loader.
  topomap::SyntheticTeachConfig sc;
  sc.image_count = 3;
  topomap::TeachRun plain;
  plain.frames = topomap::makeSyntheticTeachRun(sc).frames;
  topomap::saveTeachRun(plain, root / "plain");
  EXPECT_EQ(loadTeachFolder(root / "plain").frames.size(), 3u);
  EXPECT_THROW(loadTeachFolder(root / "missing"), Error);
}

}  // namespace
}  // namespace tango::eval
