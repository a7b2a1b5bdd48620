#include "eval/teach_folder.hpp"
#include "teach_source.hpp"

namespace tango::app {

topomap::TeachRun loadEpisodeTeachRun(const std::filesystem::path& dir) { return eval::loadTeachFolder(dir); }

}  // namespace tango::app
