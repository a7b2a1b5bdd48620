#!/usr/bin/env bash
# Installs the Debian 12 packages tango builds and tests with. Idempotent; run as root.
# Only packages that are missing are installed, so a second run takes a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  ccache                                 # the robot build reuses what the main build compiled
  libopencv-dev libopencv-contrib-dev    # imgproc, features2d, ximgproc, dnn, imgcodecs, videoio
  libeigen3-dev
  librecast-dev                          # Recast/Detour navmesh
  libassimp-dev                          # glTF/GLB, OBJ, PLY, DAE import
  libzip-dev zlib1g-dev                  # reference episodes (.zip), habitat-lab episodes (.json.gz)
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libspdlog-dev libfmt-dev
  libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-onnx                           # only to generate tiny ONNX test models
  clang libclang-rt-14-dev               # make check-sanitize / make fuzz: ASan, UBSan, libFuzzer runtimes
  slurm-wlm munge                        # only for tests/cluster/slurm_test.sh: a one-node Slurm cluster
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root: sudo $0" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
