#!/usr/bin/env bash
# One-step set-up: installs every dependency from Debian's packages, then configures and builds
# ntrailer into build/ (binaries in build/bin, plugins in build/lib/ntrailer/plugins).
set -euo pipefail
cd "$(dirname "$0")"
packages=(g++ cmake ninja-build pkg-config
          libeigen3-dev libboost-dev libboost-program-options-dev libboost-filesystem-dev
          libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib
          nlohmann-json3-dev libsqlite3-dev sqlite3 pybind11-dev python3-dev python3-numpy python3-pytest
          ccache clang libclang-rt-14-dev slurm-wlm munge coinor-libipopt-dev)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
echo "built: ./build/bin/ntrailer run configs/paper/sim1.yaml"
