#!/usr/bin/env bash
# Sweeps on a real Slurm: a private one-node cluster (tests/cluster/private_slurm.sh) runs a sharded
# sweep as a job array with the merge as a dependent job (tools/slurm/submit_sweep.sh); runs.csv
# equals the unsharded sweep's. Then one array task is cancelled mid-way (scancel), resubmitted
# alone and merged again: the same rows, none lost or duplicated.
# Args: NTRAILER_BIN SOURCE_DIR. Exit 77 (ctest: skipped) when the cluster cannot start (not root,
# Slurm not installed); with NTRAILER_REQUIRE_CLUSTER=1 (CI) that is a failure instead.
set -u
bin=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d)
source "$src/tests/cluster/private_slurm.sh"
trap 'slurm_stop; rm -rf "$tmp"' EXIT
fails=0; passes=0
ok() { echo "ok   $1"; passes=$((passes+1)); }
bad() { echo "FAIL $1"; fails=$((fails+1)); }
source "$src/tests/lib/sweep_fixture.sh"
if ! slurm_start "$tmp/slurm"; then
  if [ "${NTRAILER_REQUIRE_CLUSTER:-0}" = 1 ]; then echo "FAIL private Slurm did not start: $slurm_reason"; exit 1; fi
  echo "SKIP private Slurm did not start: $slurm_reason"; exit 77
fi
ok "private Slurm up: $(sinfo -h -o '%N %c CPUs %m MB %T')"
sim2_sweep "$tmp/sweep.yaml" cluster 7 10 "horizon=300, simulation.log_period=1"
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/ref" --jobs 2 --quiet > /dev/null 2>&1 || bad "unsharded sweep exit"
[ "$(($(wc -l < "$tmp/ref/runs.csv") - 1))" -eq 20 ] && ok "unsharded: 20 rows" || bad "unsharded row count"
# The finished runs of a shard folder as "id wall_s" lines: from results.db when the sweep keeps
# one, else from the runs' summary.json files. A run that is redone gets another wall_s.
finished() { /usr/bin/python3 - "$1" <<'EOP'
import glob, json, os, sqlite3, sys
d = sys.argv[1]
if os.path.exists(os.path.join(d, "results.db")):
    rows = sqlite3.connect(os.path.join(d, "results.db")).execute("select id, wall_s from runs").fetchall()
else:
    rows = [(os.path.basename(os.path.dirname(f)), json.load(open(f)).get("wall_s"))
            for f in glob.glob(os.path.join(d, "runs", "*", "summary.json"))]
for i, w in sorted(rows): print(i, repr(float(w)))
EOP
}
# The "id wall_s" lines of a runs.csv.
csv_walls() { /usr/bin/python3 -c 'import csv,sys
for r in csv.DictReader(open(sys.argv[1])): print(r["id"], repr(float(r["wall_s"])))' "$1"; }
submit() { NTRAILER_BIN=$bin "$src/tools/slurm/submit_sweep.sh" "$tmp/sweep.yaml" "$@"; }

# 1. Array of 3 shards + dependent merge.
read -r array merge <<< "$(submit "$tmp/a" 3)"
[ -n "$merge" ] && ok "submitted array $array, merge $merge (afterok)" || bad "submission"
slurm_wait "$merge" 180 || bad "merge job still queued after 180 s"
for i in 0 1 2; do [ "$(slurm_state "${array}_$i")" = COMPLETED ] || bad "task $i: $(slurm_state "${array}_$i")"; done
[ "$(slurm_state "$merge")" = COMPLETED ] && ok "3 tasks and the merge completed" || bad "merge: $(slurm_state "$merge"); $(cat "$tmp"/a/logs/* 2>/dev/null)"
[ "$(strip "$tmp/ref/runs.csv")" = "$(strip "$tmp/a/all/runs.csv")" ] && ok "merged runs.csv equals the unsharded sweep's" || bad "merged rows differ"
cmp -s "$tmp/ref/aggregate.json" "$tmp/a/all/aggregate.json" && ok "merged aggregate" || bad "merged aggregate differs"

# 2. Cancel task 1 mid-way, resubmit that index alone, merge again.
read -r array merge <<< "$(submit "$tmp/b" 3)"
for _ in $(seq 1200); do
  [ -n "$(finished "$tmp/b/shard-1" 2> /dev/null)" ] && break; sleep 0.05
done
scancel "${array}_1"
slurm_wait "${array}" 180 || bad "array still queued"
kept=$(finished "$tmp/b/shard-1")
done_before=$(grep -c . <<< "$kept")
[ "$(slurm_state "${array}_1")" = CANCELLED ] && [ "$done_before" -lt 7 ] && ok "task 1 cancelled after $done_before of its 7 runs" ||
  bad "task 1 not cut short: $(slurm_state "${array}_1"), $done_before runs"
[ "$(squeue -h -j "$merge" -o %T)" = PENDING ] && [ ! -e "$tmp/b/all" ] && ok "the merge did not run after the cancelled task" ||
  bad "merge after a cancelled task: $(squeue -h -j "$merge" -o '%T %r') $(slurm_state "$merge")"
scancel "$merge"
read -r array2 merge2 <<< "$(submit "$tmp/b" 3 1)"
slurm_wait "$merge2" 180 || bad "second merge still queued"
[ "$(slurm_state "$merge2")" = COMPLETED ] && ok "resubmitted task 1 ($array2) and the merge completed" || bad "resubmission: $(slurm_state "${array2}_1") $(slurm_state "$merge2")"
[ -n "$kept" ] && [ "$(grep -Fxf <(echo "$kept") <(csv_walls "$tmp/b/shard-1/runs.csv"))" = "$kept" ] &&
  ok "task 1 kept the $done_before runs finished before the cancel" || bad "finished runs redone or lost: $kept"
[ "$(strip "$tmp/ref/runs.csv")" = "$(strip "$tmp/b/all/runs.csv")" ] && ok "after the resubmission: the same rows as the unsharded sweep" || bad "rows differ after resubmission"
[ "$(cut -d, -f1 "$tmp/b/all/runs.csv" | sort | uniq -d)" = "" ] && [ "$(($(wc -l < "$tmp/b/all/runs.csv") - 1))" -eq 20 ] &&
  ok "20 rows, no id twice" || bad "lost or duplicated rows"
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
