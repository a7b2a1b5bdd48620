# TANGO_SANITIZE: every target with AddressSanitizer + UndefinedBehaviorSanitizer, the
# first report fatal (-fno-sanitize-recover). TANGO_BUILD_FUZZERS: also libFuzzer
# coverage (-fsanitize=fuzzer-no-link) on all code, so the harnesses see the library.
# Both need clang (Debian's clang + libclang-rt-14-dev); `make check-sanitize` and
# `make fuzz` configure a separate folder (build-sanitize) with both on.
if(TANGO_SANITIZE OR TANGO_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TANGO_SANITIZE / TANGO_BUILD_FUZZERS need clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # -O1 and line tables only: the sanitized build is for finding bugs, and it must build
  # fast on CI's two cores.
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer)
endif()
if(TANGO_SANITIZE)
  set(TANGO_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options(${TANGO_SANITIZE_FLAGS})
  add_link_options(${TANGO_SANITIZE_FLAGS})
  # Python loads the module into an unsanitized interpreter: the shared ASan runtime (it
  # holds UBSan's too) must be preloaded (python/CMakeLists.txt sets it for the tests).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE TANGO_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
if(TANGO_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# What a program linking these (static, instrumented) libraries must link with too: the
# installed targets and tango.pc carry it (cmake/TangoStage.cmake, TangoInstall.cmake).
set(TANGO_INSTRUMENT_LINK_FLAGS ${TANGO_SANITIZE_FLAGS})
if(TANGO_BUILD_FUZZERS)
  list(APPEND TANGO_INSTRUMENT_LINK_FLAGS -fsanitize=fuzzer-no-link)
endif()
