# One static library per stage folder (src/<stage>/**.cpp), so adding a source file
# never means editing a list. Public headers are included as "<stage>/<file>.hpp".
function(tango_add_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a stage that has only headers so far
    add_library(tango_${name} INTERFACE)
    target_include_directories(tango_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(tango_${name} INTERFACE ${ARG_DEPS})
  else()
    add_library(tango_${name} STATIC ${sources})
    target_include_directories(tango_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(tango_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    set_target_properties(tango_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  add_library(tango::${name} ALIAS tango_${name})
endfunction()

# One GoogleTest executable per stage folder (tests/<stage>/*_test.cpp), less the EXCLUDE'd
# file names.
function(tango_add_test_suite stage)
  cmake_parse_arguments(ARG "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  foreach(name ${ARG_EXCLUDE})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/${name})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${stage}_tests ${sources})
  target_include_directories(${stage}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${stage}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  # Paths are compiled in (test_util.hpp), so tests find them however they are started.
  target_compile_definitions(${stage}_tests PRIVATE TANGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    TANGO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Labelled by stage, so a run can pick whole suites (`ctest -L core`, make check-sanitize).
  gtest_discover_tests(${stage}_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${stage})
endfunction()
