#!/usr/bin/env bash
# The run-notice channel (core/include/ntrailer/run_notices.hpp, docs/plugins.md): reverse docking
# on the off-axle plant with the off-axle TV-LQR, whose reference's β_t jumps at the cusp (26.18 s),
# has that notice in summary.json's `notices` and on stderr exactly once, prefixed with the run's
# name; the same run on the standard plant has `notices: []` and no note; in a sweep the batch
# prints it once for all its runs and each row's `notices` cell holds it.
# Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
. "$(dirname "$0")/../results/batch_harness.sh"
cfg="$src/configs/scenarios/reverse-docking.yaml"
# 10 ms samples and 16 s: the TV-LQR previews 10 s, so its reference spans the cusp; ≈ 0.1 s a run.
short=(--set horizon=16 --set 'controller={plugin: tvlqr, sample_period: 0.01}' --set simulation.log_period=0.1)
offaxle=(--set plant.model=off_axle --set 'plant.hitch_offsets=[0.01, 0.01, 0.01]')
notices() { /usr/bin/python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["notices"]))' "$1"; }

"$bin" run "$cfg" "${short[@]}" "${offaxle[@]}" --out "$tmp/off" > /dev/null 2> "$tmp/off.err" || bad "off-axle run exit"
n=$(notices "$tmp/off/summary.json")
case "$n" in
  '["off-axle reference: beta_t jumps by '*' rad at the cusp t = 26.178'*) ok "summary.json notices: $n" ;;
  *) bad "summary.json notices: $n" ;;
esac
[ "$(/usr/bin/python3 -c 'import json,sys; print(len(json.loads(sys.argv[1])))' "$n")" = 1 ] && ok "one notice" || bad "notices: $n"
[ "$(grep -c 'beta_t jumps' "$tmp/off.err")" -eq 1 ] && grep -q '^reverse-docking: note: off-axle reference: beta_t jumps by' "$tmp/off.err" \
  && ok "stderr: the note once, with the run's name" || bad "stderr: $(cat "$tmp/off.err")"

"$bin" run "$cfg" "${short[@]}" --out "$tmp/std" > /dev/null 2> "$tmp/std.err" || bad "standard run exit"
[ "$(notices "$tmp/std/summary.json")" = "[]" ] && ok "no notice: []" || bad "standard notices: $(notices "$tmp/std/summary.json")"
! grep -q 'note:' "$tmp/std.err" && ok "no note on stderr" || bad "stderr: $(cat "$tmp/std.err")"

# A sweep of 3 off-axle runs on 2 workers: the batch prints the note once; every row holds it.
cat > "$tmp/sweep.yaml" <<EOT
base: $cfg
set: [horizon=16, "controller={plugin: tvlqr, sample_period: 0.01}", simulation.log_period=0.1, plant.model=off_axle,
      "plant.hitch_offsets=[0.01, 0.01, 0.01]"]
grid: {plant.initial.near_reference.x: [0, 0.01, 0.02]}
EOT
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/sw" --jobs 2 --quiet > /dev/null 2> "$tmp/sw.err" || bad "sweep exit"
[ "$(grep -c 'beta_t jumps' "$tmp/sw.err")" -eq 1 ] && grep -q 'note: off-axle reference: beta_t jumps by' "$tmp/sw.err" \
  && ok "sweep: the note once on the batch's stderr" || bad "sweep stderr: $(cat "$tmp/sw.err")"
rows=$(sqlite3 "$tmp/sw/results.db" "select count(*) from runs where notices like '[\"off-axle reference: beta_t jumps by %'")
[ "$rows" = 3 ] && ok "sweep: the notice in each row's notices cell" || bad "sweep rows with the notice: $rows"
finish
