# Thin wrapper over CMake. `make demo` and `make test` install missing Debian
# packages first (scripts/install-deps.sh, needs root), configure and build.
BUILD ?= build
ROBOT_BUILD ?= build-nosim
JOBS ?= $(shell nproc)
DEMO_OUT ?= demo_out

.PHONY: all deps configure build test test-robot demo bench python clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The robot build (TANGO_WITH_SIM=OFF: no Recast/Detour, assimp or renderer), its own folder.
$(ROBOT_BUILD)/CMakeCache.txt:
	cmake -S . -B $(ROBOT_BUILD) -DCMAKE_BUILD_TYPE=Release -DTANGO_WITH_SIM=OFF -DTANGO_BUILD_BENCH=OFF

test-robot: deps $(ROBOT_BUILD)/CMakeCache.txt
	cmake --build $(ROBOT_BUILD) -j $(JOBS)
	ctest --test-dir $(ROBOT_BUILD) --output-on-failure -j $(JOBS)

demo: deps build
	$(BUILD)/bin/tango demo --out $(DEMO_OUT)

bench: deps build
	@bash bench/run_all.sh $(BUILD)

python: configure
	cmake --build $(BUILD) -j $(JOBS) --target python

clean:
	rm -rf $(BUILD) $(ROBOT_BUILD)
