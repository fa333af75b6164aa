#!/usr/bin/env bash
# Sweeps: shards in separate processes merge to the unsharded result; an interrupted sweep
# (kill -9) resumes without losing or duplicating a row; a crashing run is recorded, not fatal
# (exit 3: a run was not simulated); results.db holds the rows runs.csv exports.
# Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
. "$(dirname "$0")/../results/batch_harness.sh"
. "$(dirname "$0")/../lib/sweep_fixture.sh"
sim2_sweep "$tmp/sweep.yaml" t 42 3 "horizon=1.5"
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/full" --jobs 2 > "$tmp/full.log" 2>&1 || bad "sweep exit"
[ "$(($(wc -l < "$tmp/full/runs.csv") - 1))" -eq 6 ] && ok "6 rows" || bad "row count"
grep -q "| ok | 6 |" "$tmp/full/aggregate.md" && ok "aggregate counts" || bad "aggregate: $(cat "$tmp/full/aggregate.md")"
head -1 "$tmp/full/runs.csv" | grep -q "^id,seed,controller.gains.2,plant.initial.x,plant.initial.theta,status,termination," && ok "columns" || bad "columns"
[ "$(sqlite3 "$tmp/full/results.db" "select count(*) from runs where termination = 'ok'")" = 6 ] && ok "results.db rows" || bad "results.db rows"
[ ! -e "$tmp/full/runs" ] && ok "no run folders by default" || bad "run folders written: $(ls "$tmp/full")"
# Reproducible: a second full sweep gives the same rows.
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/full2" --jobs 1 --quiet > /dev/null 2>&1
[ "$(strip "$tmp/full/runs.csv")" = "$(strip "$tmp/full2/runs.csv")" ] && ok "reproducible" || bad "not reproducible"
# Three shards as separate processes, merged.
for i in 0 1 2; do "$bin" sweep "$tmp/sweep.yaml" --out "$tmp/shard$i" --shard $i/3 --jobs 1 --quiet > /dev/null 2>&1 & done
wait
"$bin" merge "$tmp/merged" "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" > /dev/null 2>&1 || bad "merge exit"
[ "$(strip "$tmp/full/runs.csv")" = "$(strip "$tmp/merged/runs.csv")" ] && ok "merge equals unsharded" || bad "merge differs"
cmp -s "$tmp/full/aggregate.json" "$tmp/merged/aggregate.json" && ok "merged aggregate" || bad "merged aggregate differs"
"$bin" merge "$tmp/m2" "$tmp/shard0" "$tmp/shard0" > /dev/null 2>&1; [ $? -eq 2 ] && ok "duplicate shard refused" || bad "duplicate shard accepted"
# kill -9 in the middle, then resume.
sed -e 's/samples: 3/samples: 20/' -e 's/horizon=1.5/horizon=20/' "$tmp/sweep.yaml" > "$tmp/long.yaml"
"$bin" sweep "$tmp/long.yaml" --out "$tmp/long-ref" --jobs 2 --quiet > /dev/null 2>&1
"$bin" sweep "$tmp/long.yaml" --out "$tmp/long" --jobs 2 --quiet > /dev/null 2>&1 &
pid=$!
rows() { sqlite3 "$1" "select count(*) from runs" 2>/dev/null || echo 0; }
for _ in $(seq 200); do n=$(rows "$tmp/long/results.db"); [ "${n:-0}" -ge 5 ] && break; sleep 0.05; done
kill -9 $pid; wait $pid 2>/dev/null
done_before=$(rows "$tmp/long/results.db")
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 40 ] && ok "interrupted after $done_before of 40" || bad "not interrupted ($done_before)"
"$bin" sweep "$tmp/long.yaml" --out "$tmp/long" --jobs 2 > "$tmp/resume.log" 2>&1
grep -q "already finished, resuming" "$tmp/resume.log" && ok "resume message" || bad "no resume: $(cat "$tmp/resume.log")"
[ "$(strip "$tmp/long-ref/runs.csv")" = "$(strip "$tmp/long/runs.csv")" ] && ok "resumed rows equal an uninterrupted sweep" || bad "resumed rows differ"
grep -q "40 runs: $done_before kept, 0 changed and rerun, $((40 - done_before)) new" "$tmp/resume.log" && ok "resume counts" || bad "resume counts: $(tail -1 "$tmp/resume.log")"
# A crashing plugin is one row with its reason.
cat > "$tmp/crash.yaml" <<EOT
base: $src/configs/paper/sim2.yaml
grid: {controller.tracker: [{plugin: vfo}, {plugin: throwing, params: {segfault: true}}, {plugin: nope}]}
set: [horizon=1.5]
EOT
"$bin" sweep "$tmp/crash.yaml" --out "$tmp/crash" --plugin-path "$fixtures" --keep-runs --quiet > "$tmp/crash.log" 2>&1
[ $? -eq 3 ] && ok "exit 3 when a run was not simulated" || bad "crash sweep exit: $(cat "$tmp/crash.log")"
grep -q ",crashed," "$tmp/crash/runs.csv" && grep -q ",invalid_input," "$tmp/crash/runs.csv" && ok "terminations crashed, invalid_input" || bad "terminations"
grep -q "crashed: signal 11 (SEGV)" "$tmp/crash/runs.csv" && ok "segfault recorded" || bad "segfault: $(cat "$tmp/crash/runs.csv")"
grep -q "invalid input: error: .*no tracker plugin 'nope'" "$tmp/crash/runs.csv" && ok "invalid input recorded" || bad "invalid input row"
[ "$(grep -c ',ok,' "$tmp/crash/runs.csv")" -eq 1 ] && ok "the good run still ran" || bad "good run"
[ -s "$tmp/crash/runs/00000/timeseries.csv" ] && grep -q '"termination": "ok"' "$tmp/crash/runs/00000/summary.json" \
  && grep -q '"termination": "crashed"' "$tmp/crash/runs/00001/failure.json" && grep -q "no tracker plugin 'nope'" "$tmp/crash/runs/00002/stderr.log" \
  && ok "--keep-runs: run folders with summary, failure and stderr" || bad "--keep-runs folders: $(ls -R "$tmp/crash/runs" | head)"
# Short runs are handed to a worker ahead: a worker that crashes on a run gives the run it was
# handed next to a new worker (recorded as that run's own result, not as crashed).
cat > "$tmp/ahead.yaml" <<EOT
base: $src/configs/paper/sim2.yaml
grid: {horizon: [1.01, 1.02, 1.03, 1.04, 1.05, 1.06], controller.tracker: [{plugin: vfo}, {plugin: vfo}, {plugin: throwing, params: {segfault: true}}]}
EOT
NTRAILER_BATCH_TIMELINE="$tmp/ahead.timeline" "$bin" sweep "$tmp/ahead.yaml" --out "$tmp/ahead" --plugin-path "$fixtures" --jobs 1 --quiet > "$tmp/ahead.log" 2>&1
[ $? -eq 3 ] && [ "$(sqlite3 "$tmp/ahead/results.db" "select id from runs where termination = 'crashed' and status like 'crashed: signal 11%' order by id" | tr '\n' ' ')" = "00002 00005 00008 00011 00014 00017 " ] \
  && [ "$(sqlite3 "$tmp/ahead/results.db" "select count(*) from runs where termination = 'ok'")" = 12 ] \
  && ok "runs handed ahead: each crash is its own run's, the others ok" || bad "handed ahead: $(sqlite3 "$tmp/ahead/results.db" "select id, termination, status from runs")"
# (the timeline shows a run first handed out before the batch process knew the previous one had
# ended: its answer, or for a run its worker crashed on, the fork of the worker that replaced it;
# under ASan the runs are slow and the runs handed ahead may be just those after a crash)
awk '$3 == "run" && !($4 in r) { r[$4] = NR } $3 == "assign" && !($4 in a) { a[$4] = NR }
     $3 == "answer" && !($4 in e) { e[$4] = NR } $3 == "fork" { for (k in r) if (!(k in e)) e[k] = NR }
     END { for (i in a) if ((i - 1) in e && a[i] < e[i - 1]) n++; exit !(n > 0) }' "$tmp/ahead.timeline" \
  && ok "runs handed ahead (timeline)" || bad "no run handed ahead: $(head -40 "$tmp/ahead.timeline")"
finish
