#!/usr/bin/env bash
# Which shared libraries a plain `ntrailer run` loads (docs/performance.md, "End to end": every
# library mapped at start costs the exec, its mappings and its symbol look-ups): never SQLite (only
# sweeps and batches write a database), Ipopt (the NMPC baseline's plugin) or libboost_filesystem
# (Boost.DLL runs on std::filesystem: BOOST_DLL_USE_STD_FS, plugins/CMakeLists.txt); with STATIC=ON (the archives were found at configure time,
# app/commands/CMakeLists.txt) neither yaml-cpp nor Boost.Program_options, which are linked in.
# Usage: startup_libraries_test.sh NTRAILER SOURCE_DIR STATIC(ON|OFF)
set -euo pipefail
BIN=$1 SRC=$2 STATIC=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# LD_DEBUG=files names every object the loader maps, at start and by dlopen (the plugins).
LD_DEBUG=files LD_DEBUG_OUTPUT="$out/ld" "$BIN" run "$SRC/configs/paper/sim1.yaml" -o "$out/run" \
  --set horizon=0.01 >/dev/null 2>&1
loaded=$(cat "$out"/ld.* | sed -n 's/.*file=\([^ ]*\) .*\[0\];  generating link map/\1/p; s/.*file=\([^ ]*\) .*;  generating link map/\1/p' | sort -u)
echo "$loaded" | grep -q "libntrailer_tracker_vfo.so" || { echo "FAIL: no plugin in the loader's list:"; echo "$loaded"; exit 1; }
forbidden='sqlite|ipopt|boost_filesystem'
[[ $STATIC == ON ]] && forbidden+='|yaml-cpp|program_options'
# Matched on the file names only: a build folder whose path contains a forbidden word is no failure.
# The libraries mapped at start appear by their bare names (libsqlite3.so.0), the dlopened by path.
if bad=$(echo "$loaded" | grep -E "(^|/)[^/]*($forbidden)[^/]*$"); then
  echo "FAIL: a plain run loads $bad"
  exit 1
fi
echo "ok: $(echo "$loaded" | wc -l) libraries loaded, none of ($forbidden)"
