#!/usr/bin/env bash
# Batch commands and run outputs under failure (issue 10): a full disk (#2), stale results after an
# edit or a rebuilt plugin (#3), a hanging plugin (#7), two writers of one folder (#10), sweep
# sizes that overflow (#13), escaping (#14), bad merges (#15), exit codes of batches (#16).
# Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
. "$(dirname "$0")/batch_harness.sh"
col() { /usr/bin/python3 -c 'import csv,sys
for r in csv.DictReader(open(sys.argv[1], newline="")): print(r["id"], r[sys.argv[2]])' "$1" "$2"; }

# --- #2 disk full: the first failed write ends the run, exit 1, nothing that looks complete.
mkdir -p "$tmp/full" && ln -s /dev/full "$tmp/full/timeseries.csv.partial"
"$bin" run "$src/configs/paper/sim2.yaml" --out "$tmp/full" > "$tmp/full.log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "cannot write $tmp/full/timeseries.csv.partial: No space left on device" "$tmp/full.log" \
  && ! grep -qi "double free" "$tmp/full.log" && ok "disk full: exit 1 with the reason" || bad "disk full: exit $rc: $(cat "$tmp/full.log")"
[ ! -e "$tmp/full/summary.json" ] && [ ! -e "$tmp/full/timeseries.csv" ] && ok "disk full: no summary, no time series" || bad "disk full left files"
# the same with the rows on the writer thread (output.writer_thread): the thread's error, no hang
mkdir -p "$tmp/full-thread" && ln -s /dev/full "$tmp/full-thread/timeseries.csv.partial"
timeout 60 "$bin" run "$src/configs/paper/sim2.yaml" --set output.writer_thread=true --out "$tmp/full-thread" > "$tmp/full-thread.log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "cannot write $tmp/full-thread/timeseries.csv.partial: No space left on device" "$tmp/full-thread.log" \
  && [ ! -e "$tmp/full-thread/summary.json" ] && ok "disk full, writer thread: exit 1 with the reason" \
  || bad "disk full, writer thread: exit $rc: $(cat "$tmp/full-thread.log")"

# --- #10 one writer per folder: a held lock refuses run, sweep, compare and merge (exit 2).
cat > "$tmp/s.yaml" <<EOT
base: $tmp/base.yaml
grid: {controller.tracker: [{plugin: vfo}, {plugin: throwing}]}
set: [horizon=1.5]
EOT
cp "$src/configs/paper/sim2.yaml" "$tmp/base.yaml"
mkdir -p "$tmp/locked"; exec 9> "$tmp/locked/.lock"; flock 9
for cmd in "run $src/configs/paper/sim2.yaml --out $tmp/locked" "sweep $tmp/s.yaml --out $tmp/locked" \
           "compare $src/configs/paper/sim2.yaml --out $tmp/locked" "merge $tmp/locked $tmp/nowhere"; do
  out=$($bin $cmd 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q "in use by another ntrailer process" <<<"$out" && ok "lock: ${cmd%% *} refused" || bad "lock: ${cmd%% *}: exit $rc: $out"
done
exec 9>&-

# --- #3 resume key: unchanged runs kept, an edited base config or a rebuilt plugin reruns (and says so).
cp -r "$fixtures" "$tmp/plugins"
sw() { "$bin" sweep "$tmp/s.yaml" --out "$tmp/s" --plugin-path "$tmp/plugins" --quiet "$@" 2>&1 >/dev/null | tail -1; }
sw > /dev/null
grep -q "2 runs: 2 kept, 0 changed and rerun, 0 new" <<<"$(sw)" && ok "resume: unchanged runs kept" || bad "resume: $(sw)"
touch -d "+1 minute" "$tmp/plugins/libntrailer_tracker_throwing.so"
grep -q "2 runs: 1 kept, 1 changed and rerun, 0 new" <<<"$(sw)" && ok "resume: a rebuilt plugin reruns its run" || bad "resume rebuilt plugin"
sed -i 's/gains: \[50, 20, 5\]/gains: [50, 20, 6]/' "$tmp/base.yaml"
grep -q "2 runs: 0 kept, 2 changed and rerun, 0 new" <<<"$(sw)" && ok "resume: an edited base config reruns" || bad "resume edited base: $(sw)"
# The key hashes the base's tree with the overrides applied: comments, and a value that every run
# overrides (horizon), are not part of what the runs read.
printf '# a comment\n' >> "$tmp/base.yaml"
sed -i 's/^horizon: .*/horizon: 99  # overridden by set: [horizon=1.5]/' "$tmp/base.yaml"
grep -q "2 runs: 2 kept, 0 changed and rerun, 0 new" <<<"$(sw)" && ok "resume: a comment or an overridden value keeps the runs" || bad "resume comment: $(sw)"

# --- #7 a hanging plugin: --run-timeout ends the run (time_limit), runs.csv appears while it hangs,
# and a resumed sweep keeps the timed-out run instead of hanging again.
cat > "$tmp/h.yaml" <<EOT
base: $src/configs/paper/sim2.yaml
grid: {controller.tracker: [{plugin: vfo}, {plugin: hanging}]}
set: [horizon=1.5]
EOT
start=$(date +%s)
"$bin" sweep "$tmp/h.yaml" --out "$tmp/h" --plugin-path "$fixtures" --jobs 2 --run-timeout 4 --quiet > /dev/null 2> "$tmp/h.log" &
pid=$!; sleep 3
[ -f "$tmp/h/runs.csv" ] && grep -q ",ok," "$tmp/h/runs.csv" && ok "runs.csv written while a run still runs" || bad "no runs.csv during the sweep"
wait $pid; rc=$?
[ $rc -eq 0 ] && [ $(( $(date +%s) - start )) -lt 20 ] && ok "timeout: exit 0 within the limit" || bad "timeout: exit $rc after $(( $(date +%s) - start )) s"
grep -q "^00001 time_limit$" <<<"$(col "$tmp/h/runs.csv" termination)" && ok "timeout: termination time_limit" || bad "timeout row: $(cat "$tmp/h/runs.csv")"
timeout 10 "$bin" sweep "$tmp/h.yaml" --out "$tmp/h" --plugin-path "$fixtures" --run-timeout 4 --quiet > /dev/null 2> "$tmp/h2.log"
grep -q "2 runs: 2 kept" "$tmp/h2.log" && ok "timeout: resumed sweep keeps the timed-out run" || bad "timeout resume: $(cat "$tmp/h2.log")"
"$bin" sweep "$tmp/h.yaml" --out "$tmp/h3" --run-timeout -1 > /dev/null 2>&1; [ $? -eq 2 ] && ok "negative --run-timeout refused" || bad "negative timeout"

# --- #13 samples x grid overflow / too many runs: exit 2 with the key.
printf 'base: %s\nsamples: 9223372036854775807\ngrid: {horizon: [1, 2]}\n' "$src/configs/paper/sim2.yaml" > "$tmp/big.yaml"
out=$("$bin" sweep "$tmp/big.yaml" --out "$tmp/big" 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "big.yaml:2:10: samples: the sweep has more than 10000000 runs" <<<"$out" && ok "overflowing run count refused" || bad "overflow: exit $rc: $out"

# --- #16 exit codes: 3 when any run was not simulated, 0 when all were (whatever their termination).
"$bin" sweep "$tmp/s.yaml" --out "$tmp/e0" --plugin-path "$fixtures" --quiet > /dev/null 2>&1
[ $? -eq 0 ] && grep -q "plugin_error" "$tmp/e0/runs.csv" && ok "exit 0 with a plugin_error run" || bad "exit with plugin_error"
printf 'base: %s\ngrid: {horizon: [-1, -2]}\n' "$src/configs/paper/sim2.yaml" > "$tmp/inv.yaml"
"$bin" sweep "$tmp/inv.yaml" --out "$tmp/inv" --quiet > /dev/null 2>&1; [ $? -eq 3 ] && ok "sweep: exit 3 when every run is invalid" || bad "invalid sweep exit"
"$bin" compare "$src/configs/paper/sim2.yaml" --variant "bad: horizon=-1" --out "$tmp/ci" --no-plot > /dev/null 2>&1
[ $? -eq 3 ] && ok "compare: exit 3 with an invalid run" || bad "compare invalid exit"

# --- #14 escaping: labels with , " | in table.csv (RFC 4180) and table.md (\|).
"$bin" compare "$src/configs/paper/sim2.yaml" --variant 'a,"b"|c: horizon=1' --out "$tmp/esc" --no-plot > /dev/null 2>&1
[ "$(/usr/bin/python3 -c 'import csv,sys; print(list(csv.DictReader(open(sys.argv[1], newline="")))[0]["variant"])' "$tmp/esc/table.csv")" = 'a,"b"|c' ] \
  && ok "table.csv quotes , and \"" || bad "table.csv: $(cat "$tmp/esc/table.csv")"
grep -qF '| sim2 | a,"b"\|c | ok | ok |' "$tmp/esc/table.md" && ok "table.md escapes |" || bad "table.md: $(cat "$tmp/esc/table.md")"
[ -f "$tmp/esc/results.db" ] && [ "$(sqlite3 "$tmp/esc/results.db" 'select variant from runs')" = 'a,"b"|c' ] && ok "compare's results.db" || bad "compare results.db"

# --- #15 merge: an OUT that is one of its shards, and rows with missing fields, are refused.
"$bin" merge "$tmp/e0" "$tmp/e0" > "$tmp/m.log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "is one of its shards" "$tmp/m.log" && ok "merge: OUT = shard refused" || bad "merge OUT=shard: exit $rc $(cat "$tmp/m.log")"
mkdir -p "$tmp/cut" && head -2 "$tmp/e0/runs.csv" | sed '2s/,[^,]*$//' > "$tmp/cut/runs.csv"
"$bin" merge "$tmp/m" "$tmp/cut" > "$tmp/m.log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "cut/runs.csv: row 1 has" "$tmp/m.log" && [ ! -e "$tmp/m/results.db" ] && ok "merge: a short row refused" || bad "merge short row: exit $rc $(cat "$tmp/m.log")"

finish
