tango_add_test_suite(core DEPS tango::core yaml-cpp nlohmann_json::nlohmann_json)
tango_add_test_suite(sim DEPS tango::sim PkgConfig::LIBZIP)  # libzip writes archive fixtures
tango_add_test_suite(perception DEPS tango::perception)
tango_add_test_suite(topomap DEPS tango::topomap)
tango_add_test_suite(control DEPS tango::control nlohmann_json::nlohmann_json)
tango_add_test_suite(eval DEPS tango::eval)
tango_add_test_suite(apps DEPS tango::eval PkgConfig::LIBZIP)

# The installed tree used by a separate project (tests/install/run.sh, about 15 s).
if(TANGO_INSTALL)
  add_test(NAME install_consumer
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
endif()

# The docs stand alone: no tracked file cites a file outside the repository, and every
# docs/reference.md / docs/models_opencv.md section cited exists (tests/docs/check_citations.py).
add_test(NAME docs_citations COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_citations.py ${PROJECT_SOURCE_DIR})
