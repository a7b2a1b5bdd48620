tango_add_test_suite(core DEPS tango::core yaml-cpp nlohmann_json::nlohmann_json)
tango_add_test_suite(perception DEPS tango::perception)
tango_add_test_suite(topomap DEPS tango::topomap)
tango_add_test_suite(control DEPS tango::control nlohmann_json::nlohmann_json)
tango_add_test_suite(nav DEPS tango::nav nlohmann_json::nlohmann_json)
if(TANGO_WITH_SIM)
  tango_add_test_suite(sim DEPS tango::sim PkgConfig::LIBZIP)  # libzip writes archive fixtures
  tango_add_test_suite(eval DEPS tango::eval)
  tango_add_test_suite(apps DEPS tango::eval nlohmann_json::nlohmann_json PkgConfig::LIBZIP)
  # The CLI under hostile input: the bad-input sweep (fast version: every family but eval
  # runs and parser-stalling meshes) and kill -9 during dataset make / eval, then resume.
  # Under TANGO_SANITIZE the address-space limit of the sweep is off (ASan reserves ~20 TB).
  if(TANGO_SANITIZE)
    set(sweep_memory 0)
  else()
    set(sweep_memory 3072)
  endif()
  add_test(NAME bad_input_sweep
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_sweep.py --tango $<TARGET_FILE:tango> --quick
            --jobs 2 --memory-mb ${sweep_memory})
  add_test(NAME kill_resume
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_test.py --tango $<TARGET_FILE:tango> --kills 10)
  # COST: CTest starts the costliest tests first, so the two slowest are not the last
  # thing a parallel run waits for (a clean build has no timings of its own yet).
  set_tests_properties(bad_input_sweep kill_resume PROPERTIES TIMEOUT 1200 PROCESSORS 2 LABELS cli COST 1000)
  # A real single-node Slurm cluster runs a sharded evaluation (tests/cluster/slurm_test.sh,
  # docs/cluster.md). It needs root to start the daemons and skips (exit 77) otherwise.
  add_test(NAME cluster.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:tango>)
  set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 420 LABELS cluster)
else()
  # The robot build's commands only (the others need the simulator to make their fixtures).
  tango_add_test_suite(apps DEPS tango::nav nlohmann_json::nlohmann_json
                       EXCLUDE cli_errors_test.cpp cli_test.cpp config_command_test.cpp dataset_command_test.cpp
                               dataset_import_command_test.cpp dataset_scenes_command_test.cpp demo_command_test.cpp
                               eval_command_test.cpp navigate_replay_test.cpp render_command_test.cpp)
endif()

# The installed tree used by a separate project (tests/install/run.sh, about 15 s).
if(TANGO_INSTALL)
  add_test(NAME install_consumer
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
endif()

# The docs stand alone: no tracked file cites a file outside the repository, and every
# docs/reference.md / docs/models_opencv.md section cited exists (tests/docs/check_citations.py).
add_test(NAME docs_citations COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_citations.py ${PROJECT_SOURCE_DIR})
