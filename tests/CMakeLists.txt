tango_add_test_suite(core DEPS tango::core yaml-cpp nlohmann_json::nlohmann_json)
tango_add_test_suite(sim DEPS tango::sim PkgConfig::LIBZIP)  # libzip writes archive fixtures
tango_add_test_suite(perception DEPS tango::perception)
tango_add_test_suite(topomap DEPS tango::topomap)
tango_add_test_suite(control DEPS tango::control nlohmann_json::nlohmann_json)
tango_add_test_suite(eval DEPS tango::eval)
tango_add_test_suite(apps DEPS tango::eval PkgConfig::LIBZIP)
