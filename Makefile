# Thin wrapper over CMake. `make demo` and `make test` install missing Debian
# packages first (scripts/install-deps.sh, needs root), configure and build.
BUILD ?= build
ROBOT_BUILD ?= build-nosim
JOBS ?= $(shell nproc)
DEMO_OUT ?= demo_out
# The sanitizer + fuzzer build (clang, ASan + UBSan, libFuzzer coverage): its own folder.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_TESTS ?=       # `make check-sanitize SANITIZE_TESTS=regex`: only those CTest tests
SANITIZE_EXCLUDE ?=     # `make check-sanitize SANITIZE_EXCLUDE=regex`: all but those
SANITIZE_LABELS ?=      # `make check-sanitize SANITIZE_LABELS='core|nav'`: those suites (labels: stage names, cli)
FUZZ_SECONDS ?= 60      # per harness
SANITIZE_TARGETS ?=     # `make sanitize-build SANITIZE_TARGETS='core_tests tango'`: only those (default: all)
# Every sanitizer report is fatal; leaks are reported at exit (LSan).
SANITIZE_ENV = ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1 \
               UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

.PHONY: all deps configure build test test-robot demo bench python clean sanitize-build check-sanitize fuzz

all: build

deps:
	@bash scripts/install-deps.sh

# ccache (scripts/install-deps.sh) when present: the robot build's stage libraries and
# tests compile exactly as the main build's do, so they come from its cache.
CCACHE_FLAG = $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CCACHE_FLAG)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The robot build (TANGO_WITH_SIM=OFF: no Recast/Detour, assimp or renderer), its own folder.
$(ROBOT_BUILD)/CMakeCache.txt:
	cmake -S . -B $(ROBOT_BUILD) -DCMAKE_BUILD_TYPE=Release -DTANGO_WITH_SIM=OFF -DTANGO_BUILD_BENCH=OFF \
	  $(CCACHE_FLAG)

test-robot: deps $(ROBOT_BUILD)/CMakeCache.txt
	cmake --build $(ROBOT_BUILD) -j $(JOBS)
	ctest --test-dir $(ROBOT_BUILD) --output-on-failure -j $(JOBS)

demo: deps build
	$(BUILD)/bin/tango demo --out $(DEMO_OUT)

bench: deps build
	@bash bench/run_all.sh $(BUILD)

python: configure
	cmake --build $(BUILD) -j $(JOBS) --target python

$(SANITIZE_BUILD)/CMakeCache.txt:
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
	  -DTANGO_SANITIZE=ON -DTANGO_BUILD_FUZZERS=ON -DTANGO_BUILD_BENCH=OFF \
	  $(CCACHE_FLAG)

sanitize-build: deps $(SANITIZE_BUILD)/CMakeCache.txt
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) $(if $(strip $(SANITIZE_TARGETS)),--target $(strip $(SANITIZE_TARGETS)))

# The whole suite (C++, Python, CLI sweeps) under ASan + UBSan.
# Sanitized code runs 10-100x slower: a test without its own limit gets an hour, not CTest's
# 25 minutes (the no-gt navigate replay test takes ~23 minutes on two cores).
check-sanitize: sanitize-build
	$(SANITIZE_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) --timeout 3600 \
	  $(if $(strip $(SANITIZE_TESTS)),-R '$(strip $(SANITIZE_TESTS))') \
	  $(if $(strip $(SANITIZE_EXCLUDE)),-E '$(strip $(SANITIZE_EXCLUDE))') \
	  $(if $(strip $(SANITIZE_LABELS)),-L '$(strip $(SANITIZE_LABELS))')

# Every libFuzzer harness for FUZZ_SECONDS (tests/fuzz/run_fuzzers.sh prints the table).
fuzz: deps $(SANITIZE_BUILD)/CMakeCache.txt
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target fuzzers
	bash tests/fuzz/run_fuzzers.sh $(SANITIZE_BUILD) $(strip $(FUZZ_SECONDS))

clean:
	rm -rf $(BUILD) $(ROBOT_BUILD) $(SANITIZE_BUILD)
