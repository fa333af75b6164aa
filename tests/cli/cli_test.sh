#!/usr/bin/env bash
# End-to-end: the ntrailer command as a user runs it. Args: NTRAILER_BIN SOURCE_DIR FIXTURE_DIR
set -u
bin=$1; src=$2; fixtures=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() {  # check NAME EXPECTED_STATUS PATTERN -- command...
  local name=$1 want=$2 pattern=$3; shift 4
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $rc (want $want), pattern '$pattern'"; echo "$out" | head -20; fails=$((fails+1))
  else
    echo "ok   $name"; passes=$((passes+1))
  fi
}
cd "$src"
check help 0 "usage: ntrailer COMMAND" -- "$bin" --help
check run-help 0 "--set" -- "$bin" run --help
check plugins 0 "tracker vfo 1\.0\.0" -- "$bin" plugins
check plugins-params 0 "k_a: real > 0, default 2" -- "$bin" plugins
check validate 0 "valid \(3 trailers, tracker vfo\)" -- "$bin" validate configs/paper/sim1.yaml
check unknown-command 2 "unknown command 'fly'" -- "$bin" fly
check missing-config 2 "missing CONFIG" -- "$bin" run

printf 'horizon: 5\nplant: {lengths: [0.25], initial: {beta: [0]}}\nreference: {v: -0.2}\ncontroller: {gains: [5], tracker: {plugin: vfo}, estimators: {plugin: zero}, extra: 1}\n' > "$tmp/bad.yaml"
check bad-key 2 "bad.yaml:4:78: controller.extra: unknown key 'extra'" -- "$bin" validate "$tmp/bad.yaml"
check bad-set 2 "--set horizon: horizon: expected a finite number" -- "$bin" run configs/paper/sim2.yaml --set horizon=abc
check missing-plugin 2 "searched:" -- "$bin" validate configs/paper/sim2.yaml --set controller.tracker.plugin=nope --plugin-path /nowhere
check missing-plugin-path 2 "/nowhere/libntrailer_tracker_nope.so" -- "$bin" validate configs/paper/sim2.yaml --set controller.tracker.plugin=nope --plugin-path /nowhere

L23="[$(printf '0.25,%.0s' $(seq 22))0.25]"; G23="[$(printf '5,%.0s' $(seq 22))5]"
check exact-order 2 "controller.estimators.0: the exact beta_dot of module 1 needs Taylor order 23 > 22" -- "$bin" validate configs/paper/sim2.yaml \
  --set plant.lengths="$L23" --set controller.gains="$G23" --set 'controller.estimators={plugin: analytic}' --set 'plant.initial={near_reference: {x: 0.01}}'
check run 0 '"status": "ok"' -- "$bin" run configs/paper/sim2.yaml --set horizon=5 --out "$tmp/sim2"
for f in config.yaml timeseries.csv summary.json; do
  if [ -s "$tmp/sim2/$f" ]; then passes=$((passes+1)); else echo "FAIL missing $f"; fails=$((fails+1)); fi
done
if head -1 "$tmp/sim2/timeseries.csv" | grep -q "^t,beta_1,beta_2,beta_3,theta_N,x_N,y_N,theta_t,x_t,y_t,beta_t_1,beta_t_2,beta_t_3,e_theta,e_x,e_y,e_norm,omega_0,v_0,beta_d_1,beta_d_2,beta_d_3\(,\|$\)" \
   && [ "$(wc -l < "$tmp/sim2/timeseries.csv")" -eq 502 ]; then passes=$((passes+1)); else echo "FAIL csv header/rows"; fails=$((fails+1)); fi
# The resolved config reruns to the same result.
check rerun 0 '"status": "ok"' -- "$bin" run "$tmp/sim2/config.yaml" --out "$tmp/rerun"
if cmp -s "$tmp/sim2/timeseries.csv" "$tmp/rerun/timeseries.csv"; then passes=$((passes+1)); else echo "FAIL rerun differs"; fails=$((fails+1)); fi
check plugin-error 0 '"status": "plugin error: fixture tracker gave up' -- "$bin" run configs/paper/sim2.yaml --plugin-path "$fixtures" --set 'controller.tracker={plugin: throwing}' --out "$tmp/thr"
check default-out 0 "results in results/sim2-cli-test/" -- "$bin" run configs/paper/sim2.yaml --set horizon=0.1 --set name=sim2-cli-test
check stability-sim2 0 "worst rate -0\.949[0-9]* 1/s at tau = 0: locally exponentially stable" -- "$bin" stability configs/paper/sim2.yaml
check stability-frozen 0 "UNSTABLE" -- "$bin" stability configs/scale/n10.yaml --set 'reference.omega={offset: 0.15, amplitude: 0.15, frequency: 0.3}' --frozen 4
check stability-refuses 2 "sim1-L105.yaml: linearize: the controller's lengths differ from the plant's" -- "$bin" stability configs/paper/sim1-L105.yaml
check stability-levant 0 "no verdict: the loop is not differentiable" -- "$bin" stability configs/paper/sim2.yaml --set 'controller.estimators={plugin: levant}'
check design 0 "check: sampled loop on a line \(h = 0\.001 s\): rate -0\.23" -- "$bin" design configs/scale/n10.yaml --q 100
check design-bad-q 2 "--q -1: must be a finite number > 0" -- "$bin" design configs/scale/n10.yaml --q -1

# The schema, and the hostile inputs of issue 10: exit 2, located (or now running).
check help-exit-codes 0 "2  invalid input" -- "$bin" --help
check schema 0 "substeps: integer in \[1, 1000\], default 4" -- "$bin" schema
check schema-json 0 '"path": "simulation.log_period"' -- "$bin" schema --json
check non-string-key 2 "^error: --set controller.tracker: controller.tracker.params: keys must be strings" -- "$bin" validate configs/paper/sim2.yaml \
  --set 'controller.tracker={plugin: vfo, params: {, k_a: 2}}'
check null-key 2 "controller.tracker.params: keys must be strings" -- "$bin" validate configs/paper/sim2.yaml --set 'controller.tracker.params={~: 1}'
printf 'horizon: 5\nplant: {lengths: [0.25], initial: {beta: [0]}}\nreference: {v: -0.2}\ncontroller: {gains: [5], tracker: {plugin: vfo, params: {[a]: 1}}, estimators: {plugin: zero}}\n' > "$tmp/key.yaml"
check list-key 2 "key.yaml:4:58: controller.tracker.params: keys must be strings" -- "$bin" validate "$tmp/key.yaml"
check name-absolute 2 "name: '/tmp/x' is not a plain file name" -- "$bin" run configs/paper/sim2.yaml --set name=/tmp/x --set horizon=0.1
check name-dotdot 2 "name: '../../x' is not a plain file name" -- "$bin" run configs/paper/sim2.yaml --set name=../../x --set horizon=0.1
printf 'base: %s/configs/paper/sim2.yaml\nname: ../../x\ngrid: {controller.gains.2: [4]}\nset: [horizon=0.1]\n' "$src" > "$tmp/sweep-name.yaml"
printf 'base: %s.yaml\n' "$(printf 'x%.0s' $(seq 300))" > "$tmp/sweep-long.yaml"
check sweep-base-too-long 2 "sweep-long.yaml:1:7: base: no such config: .*File name too long" -- "$bin" sweep "$tmp/sweep-long.yaml" --quiet
check sweep-name-dotdot 2 "sweep-name.yaml:2:7: name: '../../x' is not a plain file name" -- "$bin" sweep "$tmp/sweep-name.yaml" --quiet
{ echo 'a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]'; p=a
  for n in b c d e f g h i j; do printf '%s: &%s [*%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s]\n' $n $n $p $p $p $p $p $p $p $p $p; p=$n; done; } > "$tmp/bomb.yaml"
check alias-bomb 2 "bomb.yaml:1:4: YAML anchors \(&\) and aliases \(\*\) are not accepted" -- timeout 10 "$bin" validate "$tmp/bomb.yaml"
L64="[$(printf '0.25,%.0s' $(seq 63))0.25]"; G64="[$(printf '5,%.0s' $(seq 63))5]"
check n64-runs 0 '"status": "ok"' -- "$bin" run configs/paper/sim1.yaml --set plant.lengths="$L64" --set controller.gains="$G64" \
  --set 'controller.estimators={plugin: zero}' --set horizon=0.2 --set 'plant.initial={near_reference: {x: 0.01}}' --out "$tmp/n64"
check horizon-huge 2 "horizon: the horizon \(1e\+12 s\) has 1e\+15 control samples of 0.001 s; at most 1e\+09 can run" -- "$bin" validate configs/paper/sim2.yaml --set horizon=1e12
check frequency-huge 2 "sim2.yaml:12:3: reference: the reference's rates \(up to 1e\+07 rad/s\)" -- "$bin" validate configs/paper/sim2.yaml \
  --set 'reference.v={offset: -0.2, amplitude: 0.1, frequency: 1e7}'
check omega-huge 2 "reference: the reference \(omega_t, v_t over the horizon\) overflows double precision" -- "$bin" validate configs/paper/sim2.yaml --set reference.omega=1e308
check log-period-huge 2 "--set simulation.log_period: simulation.log_period: log_period \(1e\+300 s\) must not exceed the horizon" -- "$bin" validate configs/paper/sim2.yaml --set simulation.log_period=1e300
check config-directory 2 "configs: cannot open the config file: it is a directory" -- "$bin" validate configs
check set-into-scalar 2 "controller.gains.0 is a scalar, it has no key 'foo'" -- "$bin" validate configs/paper/sim2.yaml --set controller.gains.0.foo=1
check set-duplicate 2 "--set controller.tracker: controller.tracker.params.k_a: duplicate key" -- "$bin" validate configs/paper/sim2.yaml --set 'controller.tracker={plugin: vfo, params: {k_a: 1, k_a: 2}}'
check set-blame 2 "^error: --set foo.bar: foo: unknown key 'foo'" -- "$bin" validate configs/paper/sim2.yaml --set foo.bar=1
printf 'base: %s\ngrid: {[a]: [1]}\n' "$(pwd)/configs/paper/sim2.yaml" > "$tmp/sweep-key.yaml"
check sweep-list-key 2 "sweep-key.yaml:2:8: grid: keys must be strings" -- "$bin" sweep "$tmp/sweep-key.yaml" --out "$tmp/sk"
printf 'base: %s\nrandom: {~: {uniform: [0, 1]}}\n' "$(pwd)/configs/paper/sim2.yaml" > "$tmp/sweep-null.yaml"
check sweep-null-key 2 "sweep-null.yaml:2:10: random: keys must be strings" -- "$bin" sweep "$tmp/sweep-null.yaml" --out "$tmp/sn"
printf 'base: %s\nsamples: 9.2e18\n' "$(pwd)/configs/paper/sim2.yaml" > "$tmp/sweep-samples.yaml"
check sweep-samples 2 "sweep-samples.yaml:2:10: samples: expected an integer, got '9.2e18'" -- "$bin" sweep "$tmp/sweep-samples.yaml" --out "$tmp/ss"
printf 'horizon: 5\n' > "$tmp/top.yaml"
check missing-top-key 2 "^error: .*top.yaml:1:1: missing required key 'plant'" -- "$bin" validate "$tmp/top.yaml"
rm -rf results/sim2-cli-test
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
