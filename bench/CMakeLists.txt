# One Google Benchmark program per hot path: bench/<name>_bench.cpp → bench_<name>.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${stem})
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE tango::eval benchmark::benchmark)
  # Fixture writers (tests/sim/*_fixtures.hpp) make the benchmarks' large scenes.
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
