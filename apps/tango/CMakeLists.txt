# The `tango` command: one file per command group, each registering itself. The groups
# that need the simulator (and the eval stage above it) are left out of the robot build.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(sim_sources config_command.cpp dataset_command.cpp dataset_import_command.cpp demo_command.cpp eval_command.cpp eval_merge_command.cpp
                perception_command.cpp render_command.cpp scene_command.cpp scene_dataset_options.cpp
                teach_source_sim.cpp)
list(TRANSFORM sim_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
if(TANGO_WITH_SIM)
  list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/teach_source_robot.cpp)
  set(app_libs tango::eval)
else()
  list(REMOVE_ITEM app_sources ${sim_sources})
  set(app_libs tango::nav)
endif()
add_executable(tango ${app_sources})
target_link_libraries(tango PRIVATE ${app_libs} CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(tango PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TANGO_INSTALL)
  install(TARGETS tango RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()
