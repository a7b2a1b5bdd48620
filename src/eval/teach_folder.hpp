#pragma once
// Reads either kind of teach folder: a benchmark episode folder (sim/dataset.hpp: teach
// camera and goal instance from its episode.json) or the plain layout of
// topomap/teach_run.hpp.
#include <filesystem>

#include "topomap/teach_run.hpp"

namespace tango::eval {

// tango::Error naming the file as either loader does.
topomap::TeachRun loadTeachFolder(const std::filesystem::path& dir);

}  // namespace tango::eval
