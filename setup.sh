#!/usr/bin/env bash
# The README's two commands; each works alone on a fresh clone.
#   ./setup.sh        installs what is missing (Debian packages), builds into build/ (binaries in
#                     build/bin, plugins in build/lib/ntrailer/plugins), then runs the main job:
#                     the paper's Sim1, its summary and its figures (results/sim1/)
#   ./setup.sh test   installs what is missing, builds, then runs the whole test suite (ctest);
#                     .ci/run calls this
mode=${1:-run}
case "$mode" in run|test) ;; *) echo "usage: ./setup.sh [test]" >&2; exit 2 ;; esac
set -euo pipefail
cd "$(dirname "$0")"
packages=(g++ cmake ninja-build pkg-config
          libeigen3-dev libboost-dev libboost-program-options-dev
          libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib
          nlohmann-json3-dev libsqlite3-dev sqlite3 pybind11-dev python3-dev python3-numpy python3-pytest
          ccache clang libclang-rt-14-dev slurm-wlm munge coinor-libipopt-dev libpolyclipping-dev)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ "$mode" = test ]; then
  exec ctest --test-dir build --output-on-failure -j 2
fi
./build/bin/ntrailer run configs/paper/sim1.yaml --out results/sim1
python3 tools/plot.py all results/sim1 --formats png
echo "Sim1: results/sim1/ (summary.json, timeseries.csv, config.yaml, fig4.png, fig5.png)"
