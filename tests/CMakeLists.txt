tango_add_test_suite(core DEPS tango::core yaml-cpp nlohmann_json::nlohmann_json)
tango_add_test_suite(sim DEPS tango::sim PkgConfig::LIBZIP)  # libzip writes archive fixtures
tango_add_test_suite(perception DEPS tango::perception)
tango_add_test_suite(topomap DEPS tango::topomap)
tango_add_test_suite(control DEPS tango::control nlohmann_json::nlohmann_json)
tango_add_test_suite(eval DEPS tango::eval)
tango_add_test_suite(apps DEPS tango::eval PkgConfig::LIBZIP)
# A real single-node Slurm cluster runs a sharded evaluation (tests/cluster/slurm_test.sh,
# docs/cluster.md). It needs root to start the daemons and skips (exit 77) otherwise.
add_test(NAME cluster.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:tango>)
set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 420)
