#!/usr/bin/env bash
# The SDK as an out-of-tree author uses it: install ntrailer, build the examples in
# plugins/examples/ (a tracker, saturated_tracker; an estimator, difference_estimator; a whole-vehicle
# controller, feedforward_controller) against the
# installed package, run them in the cascade with --plugin-path, and run the installed
# conformance binaries on them: the tracker with the suite's own checks, the estimator with the
# accuracy it declares (its own ctest), with none (its errors printed, the assertions skipped) and
# with a declaration it does not meet (the suite fails). Args: BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > /dev/null
for example in saturated_tracker difference_estimator feedforward_controller; do
  cmake -S "$src/plugins/examples/$example" -B "$tmp/$example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
  cmake --build "$tmp/$example" > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
done
ntrailer="$tmp/prefix/bin/ntrailer"
lib="$tmp/saturated_tracker/plugins/libntrailer_tracker_saturated.so"
est="$tmp/difference_estimator/plugins/libntrailer_estimator_difference.so"
test -f "$lib" && test -f "$est"
listing=$("$ntrailer" plugins --plugin-path "$tmp/saturated_tracker/plugins" --plugin-path "$tmp/difference_estimator/plugins")
grep -q "^tracker saturated 0.1.0" <<<"$listing"
grep -q "^estimator difference 0.1.0" <<<"$listing"
grep -q "interface: ntrailer.tracker/2" <<<"$listing"
grep -q "interface: ntrailer.estimator/2" <<<"$listing"
! grep -q "^not loaded:" <<<"$listing"
out=$("$ntrailer" run "$src/configs/paper/sim2.yaml" --plugin-path "$tmp/saturated_tracker/plugins" \
        --set 'controller.tracker={plugin: saturated}' --out "$tmp/run")
echo "$out" | grep -E '"status"|"e_norm_final"'
"$tmp/prefix/bin/tracker_conformance" --plugin "$lib"
"$ntrailer" validate "$src/configs/paper/sim2.yaml" --plugin-path "$tmp/difference_estimator/plugins" \
  --set 'controller.estimators={plugin: difference}' > /dev/null
# The estimator with its declared accuracy (the example's own ctest entry).
ctest --test-dir "$tmp/difference_estimator" --output-on-failure
# No declaration: the errors are printed, the accuracy assertions skipped (not failed).
none=$("$tmp/prefix/bin/estimator_conformance" --plugin "$est")
grep -E "^\[ measured \] sine error: [0-9.e+-]+ .*none declared" <<<"$none"
grep -q "no accuracy model for plugin 'difference' and no --max-error for sine" <<<"$none"
# A declaration it does not meet fails the suite.
if "$tmp/prefix/bin/estimator_conformance" --plugin "$est" --max-error sine=1e-6 > "$tmp/tight.log"; then
  echo "FAIL: --max-error sine=1e-6 accepted an error of 5e-4"; exit 1
fi
grep -q "the declared --max-error for sine" "$tmp/tight.log"
# The out-of-tree whole-vehicle controller: listed, drives a run, passes the controller suite.
ctl="$tmp/feedforward_controller/plugins/libntrailer_controller_feedforward.so"
listing=$("$ntrailer" plugins --plugin-path "$tmp/feedforward_controller/plugins")
grep -q "^controller feedforward 0.1.0" <<<"$listing"
"$ntrailer" run "$src/configs/paper/sim2.yaml" --plugin-path "$tmp/feedforward_controller/plugins" --set horizon=1 \
  --set 'controller={plugin: feedforward, sample_period: 0.001}' --out "$tmp/ff" > /dev/null
grep -q '"status": "ok"' "$tmp/ff/summary.json"
"$tmp/prefix/bin/controller_conformance" --plugin "$ctl"
echo "sdk: 1 passed, 0 failed"
