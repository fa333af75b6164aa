#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: a clang build in build-asan/
# (-O1 -g1, -fsanitize=address,undefined, any UB report fatal, benchmarks off), then ctest.
#   tools/sanitize.sh [CTEST ARGS...]        e.g. tools/sanitize.sh -L unit
# The same build holds the libFuzzer harnesses (NTRAILER_BUILD_FUZZERS=ON), so that .ci/run compiles
# the tree once for both: `tools/fuzz.sh --build build-asan 30` runs them (docs/reliability.md §8-§9).
# The fuzzers' coverage instrumentation (-fsanitize=fuzzer-no-link) only in the libraries that read
# their inputs (NTRAILER_FUZZ_COVERAGE=inputs): in every target it slowed the Eigen tests 1.9-2x.
# clang, not gcc: on the objects both compile it took 26 % less CPU, and the fuzzers need it.
# NTRAILER_SANITIZE_FUZZERS=OFF leaves the harnesses and the coverage instrumentation out;
# NTRAILER_SANITIZE_BUILD=DIR builds elsewhere than build-asan/ (both for measuring).
# The `sweep` test makes a plugin segfault on purpose and checks the row "crashed: signal 11":
# it runs with ASAN_OPTIONS=handle_segv=0 so that the signal reaches the batch as it would without
# ASan; every other test runs with ASan's SEGV handler on. The cluster test is left to .ci/run, and
# the two number checks (golden: every config's bits; docs.numbers) to the release suite: they run
# the configs the unit and CLI tests already run here, and took 2.9 of its 4.5 min under ASan.
# -O1 (not -O2): the ASan build is most of .ci/run's time, and -O1 is what ASan's docs suggest.
# Left to the release suite too, as too long for what they add here (`heavy` below): three closed
# loops of the baselines that run 12-56 s under ASan (0.8-4.5 s in Release), whose code the shorter
# baseline tests run here as well (docs/reliability.md §8 names, for each, the test that covers it):
#   GearChange.NmpcAndTvlqrCompleteReverseDocking        (56 s; the cusp: GearChange.OffAxleNmpcAndTvlqr…
#                                                          and GearChange.TheExactBetaDotDocks… stay)
#   Nmpc.OffAxleModelTracksAnOffAxlePlantBetter           (16 s; ControllerPlugins.NmpcPredictsWithThePlantsHitchOffsets)
#   Tvlqr.TenTrailersOnSim1OutlastTheCascadeButJackKnife  (12 s; Nmpc.TenTrailersTrackSim1, Tvlqr.Sim1Converges)
# A name in the list that no longer names a test is an error (the list cannot go stale silently).
# ASan's detect_stack_use_after_return is left at its default (off): on this suite it cost 17-24 %
# of the CPU (six of the longest tests, interleaved, at 442c9af), about 50 s of .ci/run. Turn it on
# with ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
set -euo pipefail
cd "$(dirname "$0")/.."
build=${NTRAILER_SANITIZE_BUILD:-build-asan}
fuzzers=${NTRAILER_SANITIZE_FUZZERS:-ON}
command -v clang++ > /dev/null || { echo "sanitize.sh: clang++ not found (./setup.sh installs clang)"; exit 1; }
# A build folder configured before with another compiler (gcc, before the ninth session) starts anew:
# CMake cannot change the compiler of a configured folder.
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER_ID:.*Clang\|^CMAKE_CXX_COMPILER:.*clang++$' "$build/CMakeCache.txt"; then
  echo "sanitize.sh: $build/ was configured with another compiler: removing it"; rm -rf "$build"
fi
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
source tools/compiler_launcher.sh
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++ -DNTRAILER_BUILD_FUZZERS="$fuzzers" -DNTRAILER_FUZZ_COVERAGE=inputs \
  -DNTRAILER_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" \
  "${launcher[@]}" > /dev/null
cmake --build "$build" -j "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# ctest starts the longest tests first when it knows their cost: seed that from the Release suite's
# own timings (build/, which .ci/run tests first) so that a long test does not end the run alone.
costs=Testing/Temporary/CTestCostData.txt
if [ -f "build/$costs" ] && [ ! -f "$build/$costs" ]; then
  mkdir -p "$build/$(dirname "$costs")" && cp "build/$costs" "$build/$costs"
fi
heavy=(GearChange.NmpcAndTvlqrCompleteReverseDocking Nmpc.OffAxleModelTracksAnOffAxlePlantBetter
       Tvlqr.TenTrailersOnSim1OutlastTheCascadeButJackKnife)
for t in "${heavy[@]}"; do
  ctest --test-dir "$build" -N -R "^${t//./[.]}\$" | grep -q '^Total Tests: 1$' \
    || { echo "sanitize.sh: '$t' (the list heavy) names no test"; exit 1; }
done
excluded=$(IFS='|'; echo "sweep|golden|docs.numbers|${heavy[*]}")
status=0
ctest --test-dir "$build" --output-on-failure -j 2 -LE cluster -E "^(${excluded//./[.]})\$" "$@" || status=1
ASAN_OPTIONS="$ASAN_OPTIONS:handle_segv=0" ctest --test-dir "$build" --output-on-failure -R '^sweep$' "$@" || status=1
[ $status -eq 0 ] && echo "sanitize.sh: ASan + UBSan suite green" || echo "sanitize.sh: FAILED"
exit $status
