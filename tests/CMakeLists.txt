tango_add_test_suite(core DEPS tango::core yaml-cpp nlohmann_json::nlohmann_json)
tango_add_test_suite(perception DEPS tango::perception)
tango_add_test_suite(topomap DEPS tango::topomap)
tango_add_test_suite(control DEPS tango::control nlohmann_json::nlohmann_json)
tango_add_test_suite(nav DEPS tango::nav nlohmann_json::nlohmann_json)
if(TANGO_WITH_SIM)
  tango_add_test_suite(sim DEPS tango::sim PkgConfig::LIBZIP)  # libzip writes archive fixtures
  tango_add_test_suite(eval DEPS tango::eval)
  tango_add_test_suite(apps DEPS tango::eval nlohmann_json::nlohmann_json PkgConfig::LIBZIP)
else()
  # The robot build's commands only (the others need the simulator to make their fixtures).
  tango_add_test_suite(apps DEPS tango::nav nlohmann_json::nlohmann_json
                       EXCLUDE dataset_command_test.cpp dataset_import_command_test.cpp
                               dataset_scenes_command_test.cpp demo_command_test.cpp navigate_replay_test.cpp
                               render_command_test.cpp)
endif()
