#!/usr/bin/env bash
# plant.actuator end to end: the applied inputs in timeseries.csv never exceed the bounds (magnitude
# and, logged every sample, rate); bounds far away give the unbounded run bit for bit (summary.json
# without wall_s, timeseries.csv without the command columns, which equal the applied ones); bad
# bounds exit 2 with file:line:col: key.path.
# usage: actuator_test.sh /path/to/ntrailer /path/to/source
source "$(dirname "$0")/../lib/cli_test.sh" "$@"
py=/usr/bin/python3

run() { "$bin" run configs/paper/sim2.yaml --set horizon=3 --set simulation.log_period=0.001 "$@" > /dev/null || fail "run $*"; }
run --out "$tmp/free"
run --out "$tmp/bounded" --set 'plant.actuator={omega_max: 2, v_max: 0.4, omega_rate_max: 40, v_rate_max: 2}'
run --out "$tmp/far" --set 'plant.actuator={omega_max: 1e300, v_max: 1e300, omega_rate_max: 1e300, v_rate_max: 1e300}'

"$py" - "$tmp" <<'PY' || fail "bounds / bit identity"
import csv, json, sys
tmp = sys.argv[1]
def table(run):
    with open(f"{tmp}/{run}/timeseries.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]
def summary(run):
    s = json.load(open(f"{tmp}/{run}/summary.json"))
    for timing in ("wall_s", "controller_step_median_s", "controller_step_max_s"):  # golden.py's TIMING
        s.pop(timing, None)
    return s
bad = 0
h, rows = table("bounded")
w, v = h.index("omega_0"), h.index("v_0")
prev = None
for r in rows:
    om, vv = float(r[w]), float(r[v])
    if abs(om) > 2 or abs(vv) > 0.4:
        print("beyond a magnitude bound at t =", r[0]); bad = 1; break
    if prev and (abs(om - prev[0]) > 40 * 1e-3 * (1 + 1e-12) or abs(vv - prev[1]) > 2 * 1e-3 * (1 + 1e-12)):
        print("beyond a rate bound at t =", r[0]); bad = 1; break
    prev = (om, vv)
s = summary("bounded")
if not 0 < s["saturated_fraction"] <= 1:
    print("bounded run not saturated:", s["saturated_fraction"]); bad = 1
hf, free = table("free")
hb, far = table("far")
ic, vc = hb.index("omega_0_cmd"), hb.index("v_0_cmd")
if any(r[ic] != r[hb.index("omega_0")] or r[vc] != r[hb.index("v_0")] for r in far):
    print("far bounds: command differs from applied"); bad = 1
strip = lambda r: [x for j, x in enumerate(r) if j not in (ic, vc)]
if strip(hb) != hf or [strip(r) for r in far] != free:
    print("far bounds: timeseries.csv differs from the unbounded run"); bad = 1
if summary("far") != summary("free"):
    print("far bounds: summary.json differs from the unbounded run"); bad = 1
if "omega_0_cmd" in hf:
    print("the command columns appear without plant.actuator"); bad = 1
sys.exit(bad)
PY

printf 'horizon: 1\nplant:\n  lengths: [0.25]\n  actuator:\n    omega_max: 1\n    v_rate_max: -3\nreference: {v: -0.2}\ncontroller: {gains: [5], tracker: {plugin: vfo}, estimators: {plugin: zero}}\n' > "$tmp/bad.yaml"
out=$("$bin" validate "$tmp/bad.yaml" 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "bad.yaml:6:17: plant.actuator.v_rate_max: must be > 0, got -3" <<<"$out" || fail "negative rate bound: exit $rc: $out"
out=$("$bin" validate "$tmp/bad.yaml" --set plant.actuator.v_rate_max=1 --set plant.actuator.time_constant=-0.1 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.actuator.time_constant: must be >= 0" <<<"$out" || fail "negative time constant: exit $rc: $out"
out=$("$bin" validate "$tmp/bad.yaml" --set 'plant.actuator={omega_max: 1, lag: 2}' 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.actuator.lag: unknown key 'lag'" <<<"$out" || fail "unknown actuator key: exit $rc: $out"

# plant.footprint: sizes refused below their bounds, lists of N + 1 entries.
out=$("$bin" validate "$tmp/bad.yaml" --set plant.actuator.v_rate_max=1 --set 'plant.footprint={width: [1, 1], front: [0, 0.5], rear: [-0.2, 0]}' 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.footprint.rear.0: must be >= 0, got -0.2" <<<"$out" || fail "negative rear overhang: exit $rc: $out"
printf 'horizon: 1\nplant:\n  lengths: [0.25]\n  footprint:\n    width: [0.2, 0]\n    front: [0, 0]\n    rear: [0, 0]\nreference: {v: -0.2}\ncontroller: {gains: [5], tracker: {plugin: vfo}, estimators: {plugin: zero}}\n' > "$tmp/fp.yaml"
out=$("$bin" validate "$tmp/fp.yaml" 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "fp.yaml:5:18: plant.footprint.width.1: must be > 0, got 0" <<<"$out" || fail "zero width: exit $rc: $out"
out=$("$bin" validate "$tmp/fp.yaml" --set 'plant.footprint.width=[0.2]' 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.footprint.width: needs N + 1 = 2 entries (tractor first), got 1" <<<"$out" || fail "short width list: exit $rc: $out"
out=$("$bin" validate "$tmp/fp.yaml" --set 'plant.footprint.width=[0.2, 0.2]' --set plant.footprint.tolerance=0.02 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.footprint.tolerance: must be in \[1e-06, 0.01\], got 0.02" <<<"$out" || fail "tolerance above its range: exit $rc: $out"
out=$("$bin" validate "$tmp/fp.yaml" --set 'plant.footprint.width=[0.2, 0.2]' --set plant.footprint.tolerance=1e-7 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.footprint.tolerance: must be in \[1e-06, 0.01\], got 1e-7" <<<"$out" || fail "tolerance below its range: exit $rc: $out"
out=$("$bin" validate "$tmp/fp.yaml" --set 'plant.footprint={tolerance: 0.001}' 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "plant.footprint.*width" <<<"$out" || fail "a tolerance without the sizes: exit $rc: $out"

# The NMPC plans within plant.actuator's bounds (the smaller of its own and the plant's): its commands
# never exceed them, so the actuator never has to cut one (saturated_fraction 0; with the NMPC's own
# wider bounds, the actuator would clip every sample).
"$bin" run configs/baselines/sim2-nmpc.yaml --set horizon=3 --set 'plant.actuator={omega_max: 0.5, v_max: 0.3}' \
  --out "$tmp/nmpc" > /dev/null || fail "nmpc run with plant.actuator"
"$py" - "$tmp/nmpc" <<'PY' || fail "nmpc within the actuator bounds"
import csv, json, sys
s = json.load(open(f"{sys.argv[1]}/summary.json"))
rows = list(csv.DictReader(open(f"{sys.argv[1]}/timeseries.csv")))
w = max(abs(float(r["omega_0_cmd"])) for r in rows)
v = max(abs(float(r["v_0_cmd"])) for r in rows)
ok = s["termination"] == "ok" and s["saturated_fraction"] == 0 and w <= 0.5 and v <= 0.3 and w > 0.49
print(f"nmpc: |omega_0_cmd| max {w}, |v_0_cmd| max {v}, saturated_fraction {s['saturated_fraction']}")
sys.exit(0 if ok else 1)
PY

finish actuator
