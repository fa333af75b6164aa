#!/usr/bin/env bash
# Sweep files: zipped axes (keys varied together), numeric columns for a gridded plugin block,
# per-grid-point statistics over random starts (success rate, quantiles; kept by merge), and the
# exit-2 errors of the new keys with file:line:col: key.path.
# Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
. "$(dirname "$0")/../results/batch_harness.sh"
csv_col() { /usr/bin/python3 -c 'import csv,sys
r=list(csv.DictReader(open(sys.argv[1]))); print(" ".join(x[sys.argv[2]] for x in r))' "$1" "$2"; }
# A zipped axis (T_F of module 1 with the gain k_1) times a plugin block axis: 2 x 2 = 4 runs.
cat > "$tmp/zip.yaml" <<EOT
base: $src/configs/paper/sim2.yaml
grid:
  controller.tracker: [{plugin: vfo, params: {k_a: 2, k_p: 1}}, {plugin: kanayama, params: {k_y: 2}}]
  tf:
    zip:
      controller.estimators.0.params.T_F: [0.02, 0.05]
      controller.gains.0: [40, 60]
set: [horizon=1]
EOT
"$bin" sweep "$tmp/zip.yaml" --out "$tmp/zip" --jobs 2 --quiet > "$tmp/zip.log" 2>&1 || bad "zip sweep exit: $(cat "$tmp/zip.log")"
head -1 "$tmp/zip/runs.csv" | grep -q "^id,seed,controller.tracker.plugin,controller.tracker.params.k_a,controller.tracker.params.k_p,controller.tracker.params.k_y,controller.estimators.0.params.T_F,controller.gains.0,status," \
  && ok "block columns per parameter, one column per zipped key" || bad "columns: $(head -1 "$tmp/zip/runs.csv")"
[ "$(csv_col "$tmp/zip/runs.csv" controller.tracker.plugin)" = "vfo vfo kanayama kanayama" ] && ok "plugin name column" || bad "plugin column"
[ "$(csv_col "$tmp/zip/runs.csv" controller.tracker.params.k_a)" = "2 2  " ] && [ "$(csv_col "$tmp/zip/runs.csv" controller.tracker.params.k_y)" = "  2 2" ] \
  && ok "parameters as numbers, empty where a block has none" || bad "parameter cells"
[ "$(csv_col "$tmp/zip/runs.csv" controller.estimators.0.params.T_F)" = "0.02 0.05 0.02 0.05" ] && [ "$(csv_col "$tmp/zip/runs.csv" controller.gains.0)" = "40 60 40 60" ] \
  && ok "zipped keys vary together" || bad "zip values"
[ "$(sqlite3 "$tmp/zip/results.db" "select typeof(\"controller.tracker.params.k_a\") from runs order by id limit 1")" = integer ] \
  && ok "results.db holds the parameter as a number" || bad "results.db type"
# The zipped values reach the runs: the resolved configs of run 1 say T_F 0.05 and k_1 = 60.
"$bin" sweep "$tmp/zip.yaml" --out "$tmp/zipk" --jobs 2 --keep-runs --quiet > /dev/null 2>&1
grep -q "T_F: 0.05" "$tmp/zipk/runs/00001/config.yaml" && grep -q "gains: \[60, 20, 5\]" "$tmp/zipk/runs/00001/config.yaml" \
  && grep -q "plugin: kanayama" "$tmp/zipk/runs/00003/config.yaml" && ok "the runs got the zipped values" || bad "run configs: $(grep -n "T_F\|gains" "$tmp/zipk/runs/00001/config.yaml")"
[ ! -e "$tmp/zip/points.csv" ] && ! grep -q per_point "$tmp/zip/aggregate.json" && ok "no per-point statistics with one run per point" || bad "points with samples 1"
# Per-grid-point statistics: 2 points x 6 random starts, success = ok and wrapped tail below 0.09.
cat > "$tmp/mc.yaml" <<EOT
base: $src/configs/paper/sim2.yaml
seed: 7
samples: 6
grid: {controller.gains.2: [5, 0.5]}
random: {plant.initial.x: {uniform: [-0.3, 0.3]}}
success: {below: 0.09, field: e_norm_wrapped_tail_max}
set: [horizon=8]
EOT
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/mc" --jobs 2 --quiet > /dev/null 2>&1 || bad "mc sweep exit"
/usr/bin/python3 - "$tmp/mc" <<'PY' && ok "per-point counts, success rate and quantiles agree with runs.csv" || bad "per-point statistics"
import csv, json, sys, statistics
d = sys.argv[1]
runs = list(csv.DictReader(open(f"{d}/runs.csv")))
points = list(csv.DictReader(open(f"{d}/points.csv")))
agg = json.load(open(f"{d}/aggregate.json"))["per_point"]
assert [p["controller.gains.2"] for p in points] == ["5", "0.5"], points
assert agg["success"] == {"field": "e_norm_wrapped_tail_max", "below": 0.09}
for p, a in zip(points, agg["points"]):
    rows = [r for r in runs if r["controller.gains.2"] == p["controller.gains.2"]]
    ok = [r for r in rows if r["termination"] == "ok"]
    good = [r for r in ok if r["e_norm_wrapped_tail_max"] and float(r["e_norm_wrapped_tail_max"]) < 0.09]
    assert int(p["runs"]) == len(rows) == 6 and int(p["ok"]) == len(ok) and int(p["success"]) == len(good), p
    assert float(p["success_rate"]) == len(good) / 6 == a["success_rate"]
    tails = sorted(float(r["e_norm_tail_max"]) for r in ok)
    if tails:
        assert abs(float(p["e_norm_tail_max_p50"]) - statistics.median(tails)) <= 1e-15 * max(tails)
        assert float(p["e_norm_tail_max_p05"]) <= float(p["e_norm_tail_max_p50"]) <= float(p["e_norm_tail_max_p95"])
        assert a["e_norm_tail_max"]["p50"] == float(p["e_norm_tail_max_p50"])
rates = [float(p["success_rate"]) for p in points]
assert 0 < rates[0] < 1 and rates[1] == 0, rates  # the threshold splits k_3 = 5's starts; k_3 = 0.5 jack-knifes
PY
grep -q "per grid point (success: ok and e_norm_wrapped_tail_max < 0.09" "$tmp/mc/aggregate.md" && ok "aggregate.md per-point table" || bad "aggregate.md: $(cat "$tmp/mc/aggregate.md")"
for i in 0 1; do "$bin" sweep "$tmp/mc.yaml" --out "$tmp/mc$i" --shard $i/2 --jobs 1 --quiet > /dev/null 2>&1; done
"$bin" merge "$tmp/mcm" "$tmp/mc0" "$tmp/mc1" > /dev/null 2>&1
cmp -s "$tmp/mc/points.csv" "$tmp/mcm/points.csv" && ok "merge recomputes the per-point statistics" || bad "merged points.csv differs"
# Errors: exit 2 at file:line:col: key.path.
check() {  # NAME EXPECTED-REGEX YAML-BODY
  printf 'base: %s/configs/paper/sim2.yaml\n%s\n' "$src" "$3" > "$tmp/$1.yaml"
  "$bin" sweep "$tmp/$1.yaml" --out "$tmp/$1" --quiet > "$tmp/$1.log" 2>&1
  local code=$?
  [ $code -eq 2 ] && grep -q "$2" "$tmp/$1.log" && ok "error $1" || bad "error $1 (exit $code): $(cat "$tmp/$1.log")"
}
check zip-lengths "zip-lengths.yaml:2:67: grid.tf.zip.controller.gains.1: has 3 values, controller.gains.0 has 2: zipped keys vary together and need equally many values" \
  'grid: {tf: {zip: {controller.gains.0: [1, 2], controller.gains.1: [1, 2, 3]}}}'
check zip-empty "zip-empty.yaml:2:18: grid.tf.zip: expected a map KEY.PATH: \[values\] of the keys varied together" 'grid: {tf: {zip: {}}}'
check zip-key "zip-key.yaml:2:13: grid.tf.zap: unknown key 'zap'; allowed: zip" 'grid: {tf: {zap: {horizon: [1]}}}'
check zip-twice "zip-twice.yaml:2:37: grid.b: horizon is varied twice (also by grid.a)" 'grid: {a: {zip: {horizon: [1]}}, b: {zip: {horizon: [2]}}}'
check grid-random "grid-random.yaml:3:27: random.plant.initial.x: plant.initial.x is varied twice (also by grid.plant.initial.x)" \
  "$(printf 'grid: {plant.initial.x: [0]}\nrandom: {plant.initial.x: {uniform: [0, 1]}}')"
check block-column "block-column.yaml:2:64: grid.controller.tracker: controller.tracker.params.k_a is varied twice (also by grid.controller.tracker.params.k_a)" \
  'grid: {controller.tracker.params.k_a: [1], controller.tracker: [{plugin: vfo, params: {k_a: 2}}]}'
check success-field "success-field.yaml:2:18: success.field: not a real column of the results schema" 'success: {field: status}'
check success-key "success-key.yaml:2:11: success.above: unknown key 'above'; allowed: below field" 'success: {above: 1}'
finish
