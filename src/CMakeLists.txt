# Dependencies point downward only: eval → nav → control/topomap/perception → core, and
# eval → sim → core. The robot side (core .. nav) never links the simulator.
# nlohmann_json is public: core/config.hpp and the sim/eval file formats include it.
tango_add_stage(core
  DEPS ${OpenCV_LIBS} Eigen3::Eigen fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)
target_include_directories(tango_core SYSTEM PUBLIC $<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>)
tango_add_version_source(tango_core)
tango_add_stage(perception
  DEPS tango::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(topomap
  DEPS tango::perception
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(control
  DEPS tango::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
tango_add_stage(nav
  DEPS tango::control tango::topomap tango::perception
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
if(TANGO_WITH_SIM)
  tango_add_stage(sim
    DEPS tango::core TBB::tbb
    PRIVATE_DEPS recast::recast assimp::assimp nlohmann_json::nlohmann_json yaml-cpp PkgConfig::LIBZIP ZLIB::ZLIB)
  tango_add_stage(eval
    DEPS tango::nav tango::control tango::topomap tango::perception tango::sim TBB::tbb
    PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
endif()

# Sanitizer / fuzzer builds compile at -O1 (cmake/Sanitize.cmake), where the brute-force
# descriptor search, most of a sanitized classical no-gt step, is not vectorised. Its 8-lane
# loops are exact without reassociation, so -O2 keeps the results and the instrumentation.
if(TANGO_SANITIZE OR TANGO_BUILD_FUZZERS)
  set_source_files_properties(perception/classical/descriptor_knn.cpp PROPERTIES COMPILE_OPTIONS -O2)
endif()
