# libFuzzer harnesses, one per parser of outside data (fuzz_util.hpp says what counts as
# a finding). Built with clang when TANGO_BUILD_FUZZERS is on (`make fuzz` does that in
# the sanitizer build folder); run them with tests/fuzz/run_fuzzers.sh.
set(TANGO_FUZZ_HARNESSES npy image map episode config hm3d_semantic segments_text mesh episode_import)
foreach(h ${TANGO_FUZZ_HARNESSES})
  add_executable(${h}_fuzz ${h}_fuzz.cpp)
  target_link_libraries(${h}_fuzz PRIVATE tango::eval nlohmann_json::nlohmann_json)
  target_link_options(${h}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# The seed corpora (valid files from tango's writers and earlier bad inputs).
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_include_directories(fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_seeds PRIVATE tango::eval nlohmann_json::nlohmann_json PkgConfig::LIBZIP)  # reference_fixtures.hpp
# reference_fixtures.hpp looks for an optional archive relative to the source tree.
target_compile_definitions(fuzz_seeds PRIVATE TANGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Next to `tango`, where run_fuzzers.sh looks for them.
set(harness_targets ${TANGO_FUZZ_HARNESSES})
list(TRANSFORM harness_targets APPEND _fuzz)
set_target_properties(${harness_targets} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set_target_properties(fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# What `make fuzz` builds: the harnesses and their seeds, not the whole sanitized tree.
add_custom_target(fuzzers DEPENDS ${harness_targets} fuzz_seeds)
