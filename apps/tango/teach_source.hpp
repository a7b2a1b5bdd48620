#pragma once
// The teach run of `map build --episode DIR`. The simulator build also reads benchmark
// episode folders (eval::loadTeachFolder, teach_source_sim.cpp); the robot build
// (TANGO_WITH_SIM=OFF, teach_source_robot.cpp) reads the plain layout only.
#include <filesystem>

#include "topomap/teach_run.hpp"

namespace tango::app {

topomap::TeachRun loadEpisodeTeachRun(const std::filesystem::path& dir);

}  // namespace tango::app
