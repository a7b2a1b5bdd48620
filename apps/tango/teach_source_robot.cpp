#include "teach_source.hpp"

namespace tango::app {

topomap::TeachRun loadEpisodeTeachRun(const std::filesystem::path& dir) { return topomap::loadTeachRun(dir); }

}  // namespace tango::app
