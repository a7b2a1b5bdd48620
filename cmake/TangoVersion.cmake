# tango::core::version() and gitCommit(): the project version and the commit, written into a
# generated source when CMake configures (not at each build, so a commit does not relink
# every program). Outside a git checkout (a release tarball) the commit is "unknown".
function(tango_add_version_source target)
  set(TANGO_GIT_COMMIT unknown)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE status ERROR_QUIET)
    if(status EQUAL 0 AND commit)
      set(TANGO_GIT_COMMIT ${commit})
    endif()
  endif()
  set(generated ${PROJECT_BINARY_DIR}/generated/core/version.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/src/core/version.cpp.in ${generated} @ONLY)
  target_sources(${target} PRIVATE ${generated})
  message(STATUS "tango ${PROJECT_VERSION} (commit ${TANGO_GIT_COMMIT})")
endfunction()
