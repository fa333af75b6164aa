#!/usr/bin/env bash
# Sweep throughput (docs/performance.md, "Sweep throughput" and "Sweep overhead").
#   tests/bench/sweep_throughput.sh [NTRAILER_BIN]            1,000 short runs (Sim2, 0.5 s horizon) with
#       --jobs 1 and --jobs 2: runs per second for each (median of 3) and the speed-up.
#   tests/bench/sweep_throughput.sh overhead [NTRAILER_BIN] [REPS]   tests/bench/sweep_overhead.py: a
#       200-run × 0.5 s Sim2 sweep at --jobs 1 and --jobs 2 against one 100-s Sim2 `ntrailer run`,
#       interleaved REPS times (default 7): medians of wall and CPU time and the ratios sweep / run.
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=throughput
if [[ "${1:-}" == overhead ]]; then mode=overhead; shift; fi
bin=$(realpath "${1:-build/bin/ntrailer}")
reps=${2:-7}
if [[ $mode == overhead ]]; then exec python3 tests/bench/sweep_overhead.py --runs "$reps" "$bin"; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sweep_file() {  # sweep_file SAMPLES
  cat > "$tmp/sweep.yaml" <<EOT
base: $PWD/configs/paper/sim2.yaml
name: throughput
seed: 1
samples: $1
random: {plant.initial.x: {uniform: [-0.1, 0.1]}}
set: [horizon=0.5]
EOT
}
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

sweep_file 1000
rate() {  # rate JOBS -> runs/s, median of 3
  local r=()
  for i in 1 2 3; do
    rm -rf "$tmp/out"
    local t0 t1; t0=$(date +%s.%N)
    "$bin" sweep "$tmp/sweep.yaml" --out "$tmp/out" --jobs "$1" --quiet > /dev/null 2>&1
    t1=$(date +%s.%N)
    r+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { print 1000 / (b - a) }')")
  done
  printf '%s\n' "${r[@]}" | median
}
r1=$(rate 1); r2=$(rate 2)
printf 'sweep throughput, 1000 runs of 0.5 s (median of 3): 1 job %.1f runs/s, 2 jobs %.1f runs/s, speed-up %.2fx (nproc %s)\n' \
  "$r1" "$r2" "$(awk -v a="$r1" -v b="$r2" 'BEGIN { print b / a }')" "$(nproc)"
