# tango::core::version() and gitCommit(): the project version and the commit, written into a
# generated source when CMake configures. A new commit (or checkout) re-runs the configure
# step at the next build, so `tango --version` and the results' git_commit never name an
# older commit. Outside a git checkout (a release tarball) the commit is "unknown".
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
      # HEAD, the branch it names, the branch's folder (a packed branch's first new commit
      # creates its file there) and packed-refs: a change to any of them means another commit.
      execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
        OUTPUT_VARIABLE ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      set(watched HEAD packed-refs)
      if(ref)
        get_filename_component(ref_dir ${ref} DIRECTORY)
        list(APPEND watched ${ref} ${ref_dir})
      endif()
      foreach(path ${watched})
        execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${path}
          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(file AND EXISTS ${file})
          set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
        endif()
      endforeach()
    endif()
  endif()
  set(generated ${PROJECT_BINARY_DIR}/generated/core/version.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/src/core/version.cpp.in ${generated} @ONLY)
  target_sources(${target} PRIVATE ${generated})
  message(STATUS "tango ${PROJECT_VERSION} (commit ${TANGO_GIT_COMMIT})")
endfunction()
