#!/usr/bin/env bash
# sweep --lanes (issue 14 goal 4): a random Sim1 sweep in lanes gives the scalar sweep's rows (every
# field within 1e-9 relative to max(|x|, 0.01), the same ids, terminations and resume keys: a lanes
# output resumes as scalar and back); a tracker without a lane version runs scalar with a notice on
# stderr (rows bit-identical); --lanes 8 / 3 refused (exit 2); --keep-runs runs scalar with a notice.
# Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
. "$(dirname "$0")/../results/batch_harness.sh"
. "$(dirname "$0")/../lib/sweep_fixture.sh"
if ! grep -qw avx2 /proc/cpuinfo; then
  "$bin" sweep /dev/null --lanes 4 > /dev/null 2>&1; [ $? -eq 2 ] && ok "no AVX2: --lanes 4 refused" || bad "--lanes 4 without AVX2"
  finish; exit
fi
cat > "$tmp/mc.yaml" <<EOT
base: $src/configs/paper/sim1.yaml
name: mc
seed: 3
samples: 10
set: [horizon=4]
random:
  plant.initial.beta.0: {uniform: [-0.4, 0.4]}
  plant.initial.theta: {uniform: [1.07, 2.07]}
  plant.initial.x: {uniform: [-0.5, 0.5]}
EOT
# within FILE_A FILE_B: same rows, ids and text fields; numbers within 1e-9 of max(|x|, 0.01)
within() { /usr/bin/python3 -c 'import csv,sys
a=list(csv.DictReader(open(sys.argv[1]))); b=list(csv.DictReader(open(sys.argv[2])))
t={"wall_s","controller_step_median_s","controller_step_max_s"}; worst=0
assert len(a)==len(b)>0, "row counts"
for x,y in zip(a,b):
  for k in x:
    if k in t or x[k]==y[k]: continue
    d=abs(float(x[k])-float(y[k]))/max(abs(float(x[k])),0.01); worst=max(worst,d)
    assert d<1e-9, (x["id"],k,x[k],y[k])
print("worst %.3g" % worst)' "$1" "$2"; }
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/scalar" --jobs 1 --quiet > /dev/null 2>&1 || bad "scalar sweep exit"
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/lanes" --jobs 2 --lanes 4 --quiet > /dev/null 2> "$tmp/lanes.err" || bad "lanes sweep exit"
w=$(within "$tmp/scalar/runs.csv" "$tmp/lanes/runs.csv" 2>&1) && ok "lanes rows = scalar rows ($w)" || bad "lanes rows: $w"
! grep -q -- "--lanes" "$tmp/lanes.err" && ok "no notice when every run has lanes" || bad "stderr: $(cat "$tmp/lanes.err")"
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/auto" --jobs 1 --lanes auto --quiet > /dev/null 2>&1
[ "$(strip "$tmp/lanes/runs.csv")" = "$(strip "$tmp/auto/runs.csv")" ] && ok "--lanes auto = --lanes 4 here" || bad "auto differs"
# Resume keys are the scalar runs': each output resumes under the other mode with every run kept.
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/lanes" --jobs 1 > /dev/null 2> "$tmp/r1.log"
grep -q "10 runs: 10 kept, 0 changed and rerun, 0 new" "$tmp/r1.log" && ok "lanes output resumes scalar" || bad "resume: $(tail -1 "$tmp/r1.log")"
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/scalar" --jobs 1 --lanes 4 > /dev/null 2> "$tmp/r2.log"
grep -q "10 runs: 10 kept, 0 changed and rerun, 0 new" "$tmp/r2.log" && ok "scalar output resumes in lanes" || bad "resume: $(tail -1 "$tmp/r2.log")"
# A tracker without a lane version: scalar runs, a notice, rows bit-identical to --lanes 1.
sed 's/^set: .*/set: [horizon=4, "controller.tracker={plugin: kanayama}"]/' "$tmp/mc.yaml" > "$tmp/kan.yaml"
"$bin" sweep "$tmp/kan.yaml" --out "$tmp/kan1" --jobs 1 --quiet > /dev/null 2>&1
"$bin" sweep "$tmp/kan.yaml" --out "$tmp/kan4" --jobs 1 --lanes 4 --quiet > /dev/null 2> "$tmp/kan.err"
grep -q "tracker 'kanayama' has no lane version; these runs run one by one" "$tmp/kan.err" && ok "fallback notice" || bad "no notice: $(cat "$tmp/kan.err")"
[ "$(grep -c "no lane version" "$tmp/kan.err")" -eq 1 ] && ok "notice once" || bad "notice repeated"
[ "$(strip "$tmp/kan1/runs.csv")" = "$(strip "$tmp/kan4/runs.csv")" ] && ok "fallback rows bit-identical" || bad "fallback rows differ"
# Refused widths; --keep-runs.
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/x8" --lanes 8 > /dev/null 2> "$tmp/x8.err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--lanes 8: needs AVX-512\|--lanes 8: the 8-lane" "$tmp/x8.err" && ok "--lanes 8 refused ($(head -1 "$tmp/x8.err"))" || bad "--lanes 8: $rc $(cat "$tmp/x8.err")"
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/x3" --lanes 3 > /dev/null 2>&1; [ $? -eq 2 ] && ok "--lanes 3 refused" || bad "--lanes 3"
"$bin" sweep "$tmp/mc.yaml" --out "$tmp/keep" --lanes 4 --keep-runs --quiet > /dev/null 2> "$tmp/keep.err"
grep -q "keep-runs writes each run's time series" "$tmp/keep.err" && [ -f "$tmp/keep/runs/$(sed -n 2p "$tmp/keep/runs.csv" | cut -d, -f1)/timeseries.csv" ] \
  && ok "--keep-runs: scalar with a notice" || bad "--keep-runs: $(cat "$tmp/keep.err")"
finish
