#!/usr/bin/env bash
# Sweep throughput (docs/performance.md, "Sweep throughput" and "Sweep overhead").
#   tests/bench/sweep_throughput.sh [NTRAILER_BIN]            1,000 short runs (Sim2, 0.5 s horizon) with
#       --jobs 1 and --jobs 2: runs per second for each (median of 3) and the speed-up.
#   tests/bench/sweep_throughput.sh overhead [NTRAILER_BIN] [REPS]   a 200-run × 0.5 s Sim2 sweep at --jobs 1
#       and --jobs 2 against one 100-s Sim2 `ntrailer run` (the same simulated time, default logging),
#       interleaved REPS times (default 7): medians of wall and CPU time (user + system of the process
#       and its workers) and the ratios sweep / run.
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=throughput
if [[ "${1:-}" == overhead ]]; then mode=overhead; shift; fi
bin=$(realpath "${1:-build/bin/ntrailer}")
reps=${2:-7}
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

if [[ $mode == throughput ]]; then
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
  exit 0
fi

sweep_file 200
timed() {  # timed NAME CMD... -> appends "wall cpu" to $tmp/NAME
  /usr/bin/time -o "$tmp/t" -f '%e %U %S' "$@" > /dev/null 2>&1
  awk '{ print $1, $2 + $3 }' "$tmp/t" >> "$tmp/$name"
}
for ((i = 0; i < reps; i++)); do
  rm -rf "$tmp/run" "$tmp/s1" "$tmp/s2"
  name=run timed "$bin" run configs/paper/sim2.yaml --set horizon=100 --out "$tmp/run"
  name=j1 timed "$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s1" --jobs 1 --quiet
  name=j2 timed "$bin" sweep "$tmp/sweep.yaml" --out "$tmp/s2" --jobs 2 --quiet
done
col() { awk -v c="$2" '{ print $c }' "$tmp/$1" | median; }
rw=$(col run 1); rc=$(col run 2)
printf 'sweep overhead, %s interleaved repetitions (medians; load average %s, nproc %s)\n' "$reps" \
  "$(cut -d' ' -f1 /proc/loadavg)" "$(nproc)"
printf '  one 100-s Sim2 run          wall %6.3f s  cpu %6.3f s\n' "$rw" "$rc"
for j in 1 2; do
  w=$(col j$j 1); c=$(col j$j 2)
  printf '  200 x 0.5 s sweep, %s job%s   wall %6.3f s  cpu %6.3f s   sweep/run: wall %.2fx, cpu %.2fx\n' \
    "$j" "$([[ $j == 1 ]] && echo ' ' || echo s)" "$w" "$c" "$(awk -v a="$w" -v b="$rw" 'BEGIN { print a / b }')" \
    "$(awk -v a="$c" -v b="$rc" 'BEGIN { print a / b }')"
done
printf '  speed-up 2 jobs / 1 job: wall %.2fx\n' "$(awk -v a="$(col j1 1)" -v b="$(col j2 1)" 'BEGIN { print a / b }')"
