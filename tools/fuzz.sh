#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang into build-fuzz/ and runs each of them:
# first every seed and recorded regression input once, then SECONDS of fuzzing (default 60).
# Fails on any crash, sanitizer report, uncaught non-input exception, timeout or memory blow-up.
#   tools/fuzz.sh [--build DIR] [SECONDS] [HARNESS...]        HARNESS: config, sweep (default: all)
# --build DIR: the harnesses of another build folder configured with NTRAILER_BUILD_FUZZERS=ON, e.g.
# build-asan/ (tools/sanitize.sh builds them there; .ci/run uses it so as to compile the tree once):
# it is brought up to date, not configured. DIR below stands for build-fuzz/ or that folder.
# New inputs the fuzzer finds are kept in DIR/fuzz/corpus-HARNESS (reused by the next run);
# a failing input is written to DIR/fuzz/HARNESS-crash-* (or -timeout-, -oom-): copy it to
# tests/fuzz/regressions/HARNESS/ with a name saying what it is. docs/reliability.md has more.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-fuzz
configure=1
if [ "${1:-}" = --build ]; then
  [ -n "${2:-}" ] || { echo "fuzz.sh: --build needs a build folder"; exit 2; }
  build=${2%/}; configure=0; shift 2
  grep -q '^NTRAILER_BUILD_FUZZERS:[A-Z]*=ON$' "$build/CMakeCache.txt" 2> /dev/null \
    || { echo "fuzz.sh: $build/ is no build folder configured with NTRAILER_BUILD_FUZZERS=ON (tools/sanitize.sh makes build-asan/)"; exit 2; }
fi
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(config sweep)
command -v clang++ > /dev/null || { echo "fuzz.sh: clang++ not found (./setup.sh installs clang)"; exit 1; }
if [ $configure -eq 1 ]; then
  source tools/compiler_launcher.sh
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_COMPILER=clang++ \
    -DNTRAILER_BUILD_FUZZERS=ON -DNTRAILER_BUILD_TESTS=OFF -DNTRAILER_BUILD_BENCHMARKS=OFF "${launcher[@]}" > /dev/null
fi
cmake --build "$build" -j "$(nproc)" --target fuzzers
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
work=$build/fuzz
mkdir -p "$work"
# Inputs of a harness to replay: its seeds, its regressions (and the repository's configs).
inputs() {
  find "tests/fuzz/seeds/$1" "tests/fuzz/regressions/$1" -type f ! -name '.*' ! -name '*.md' 2>/dev/null
  [ "$1" != config ] || find configs -name '*.yaml'
}
# One harness: replay, then fuzz; its report to $work/$h.report, one line per failure to $work/$h.failed,
# and $work/$h.done once it has ended (a harness without it did not finish: a failure).
fuzz_one() {
  local h=$1 bin=$build/bin/fuzz_$1 n=0 f
  local common=(-timeout=10 -rss_limit_mb=2048 -dict=tests/fuzz/yaml.dict)
  : > "$work/$h.failed"; rm -f "$work/$h.done"
  echo "== fuzz_$h: replaying seeds and regressions"
  # The inputs that pass seed the fuzzing (one that fails would stop it at once).
  rm -rf "$work/seeds-$h"; mkdir -p "$work/seeds-$h" "$work/corpus-$h"
  while IFS= read -r f; do
    n=$((n + 1))
    if "$bin" "${common[@]}" "$f" > "$work/replay-$h.log" 2>&1; then
      cp "$f" "$work/seeds-$h/$(echo "$f" | tr / _)"
    else
      echo "FAIL fuzz_$h $f"
      grep -E "FINDING|ERROR|SUMMARY|runtime error|timeout|out-of-memory" "$work/replay-$h.log" | head -3 | cut -c1-300
      echo "$h:$f" >> "$work/$h.failed"
    fi
  done < <(inputs "$h" | sort)
  echo "   $n inputs replayed"
  echo "== fuzz_$h: fuzzing for ${seconds}s"
  if ! "$bin" "${common[@]}" -max_total_time="$seconds" -print_final_stats=1 \
       -artifact_prefix="$work/$h-" "$work/corpus-$h" "$work/seeds-$h" > "$work/$h.log" 2>&1; then
    tail -40 "$work/$h.log"
    echo "$h:fuzzing (see $work/$h.log and $work/$h-*)" >> "$work/$h.failed"
  fi
  grep -E "^(stat::number_of_executed_units|stat::new_units_added)|^Done " "$work/$h.log" | sed 's/^/   /' || true
  touch "$work/$h.done"
}
for h in "${harnesses[@]}"; do
  [ -x "$build/bin/fuzz_$h" ] || { echo "fuzz.sh: no harness '$h'"; exit 2; }
done
# The harnesses run side by side (one per core), each report printed whole when all have ended.
pids=()
for h in "${harnesses[@]}"; do
  fuzz_one "$h" > "$work/$h.report" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || true; done
failed=()
for h in "${harnesses[@]}"; do
  cat "$work/$h.report"
  [ -f "$work/$h.done" ] || echo "$h:did not finish (see $work/$h.report)" >> "$work/$h.failed"
  while IFS= read -r line; do failed+=("$line"); done < "$work/$h.failed"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${#failed[@]} failure(s):"; printf '  %s\n' "${failed[@]}"
  exit 1
fi
echo "fuzz.sh: no findings"
