# The `tango` command: one file per command group, each registering itself.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tango ${app_sources})
target_link_libraries(tango PRIVATE tango::eval CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(tango PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TANGO_INSTALL)
  install(TARGETS tango RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()
