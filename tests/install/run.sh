#!/usr/bin/env bash
# The install test: installs the built tree into a fresh prefix and uses it as a user
# would. Usage: tests/install/run.sh <tango build dir> [work dir]
#  1. cmake --install into <work>/prefix (the whole tree, listed);
#  2. the consumer project (tests/install) with find_package(tango COMPONENTS control),
#     configured with assimp and TBB hidden, built and run;
#  3. the same program built from pkg-config's flags alone, and run;
#  4. the installed CLI and Python package print their version;
#  5. a parent project add_subdirectory()s the source tree (configure only).
set -euo pipefail
build=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=${2:-$(mktemp -d)}
rm -rf "$work"/prefix "$work"/consumer "$work"/parent
mkdir -p "$work"
prefix=$work/prefix
step() { printf '== %s (%ds)\n' "$1" "$SECONDS"; }

step "install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work"/install.log
(cd "$prefix" && find . -maxdepth 3 -not -path './include/tango/*/*' | sort | sed 's|^\./||')

# The compiler that built tango (a sanitizer build's libraries need clang's runtime).
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build"/CMakeCache.txt)
cxx=${cxx:-c++}
# A sanitizer build's Python module needs the ASan runtime loaded before the interpreter's
# own allocations (as the Python tests do, python/CMakeLists.txt); CPython's exit leaks are not tango's.
python_env=()
if grep -q '^TANGO_SANITIZE:BOOL=ON' "$build"/CMakeCache.txt; then
  python_env=(LD_PRELOAD="$("$cxx" -print-file-name=libclang_rt.asan-x86_64.so)"
              ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1)
fi

step "consumer: find_package(tango REQUIRED COMPONENTS control)"
cmake -S "$source_dir"/tests/install -B "$work"/consumer -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  --no-warn-unused-cli -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON \
  > "$work"/consumer.log
cmake --build "$work"/consumer >> "$work"/consumer.log
"$work"/consumer/consumer

step "consumer from pkg-config"
flags=$(PKG_CONFIG_PATH="$prefix"/lib/pkgconfig pkg-config --cflags --libs tango)
# -w: OpenCV 4.6's headers warn under C++20 (CMake consumers get them as system headers).
"$cxx" -std=c++20 -O1 -w "$source_dir"/tests/install/main.cpp -o "$work"/consumer_pc $flags
"$work"/consumer_pc

step "installed CLI and Python package"
"$prefix"/bin/tango --version
site=$(echo "$prefix"/lib/python3*/dist-packages)
if [ -d "$site" ]; then  # not in a -DTANGO_BUILD_PYTHON=OFF build
  env "${python_env[@]}" PYTHONPATH="$site" /usr/bin/python3 -c \
    'import tango; print("python tango", tango.__version__, tango.__file__)'
fi

step "add_subdirectory from a parent project (configure)"
cmake -S "$source_dir"/tests/install/subdirectory -B "$work"/parent -DTANGO_SOURCE_DIR="$source_dir" \
  > "$work"/parent.log
step "install test passed"
