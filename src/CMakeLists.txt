# Dependencies point downward only: eval → control/topomap/perception → sim/core.
# nlohmann_json is public: core/config.hpp and the sim/eval file formats include it.
tango_add_stage(core
  DEPS ${OpenCV_LIBS} Eigen3::Eigen fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
target_include_directories(tango_core SYSTEM PUBLIC $<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>)
tango_add_version_source(tango_core)
tango_add_stage(sim
  DEPS tango::core TBB::tbb
  PRIVATE_DEPS recast::recast assimp::assimp nlohmann_json::nlohmann_json yaml-cpp PkgConfig::LIBZIP ZLIB::ZLIB)
tango_add_stage(perception
  DEPS tango::sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(topomap
  DEPS tango::perception tango::sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(control
  DEPS tango::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(eval
  DEPS tango::control tango::topomap tango::perception tango::sim TBB::tbb
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
