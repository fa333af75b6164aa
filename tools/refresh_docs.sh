#!/usr/bin/env bash
# Reruns every run the docs show and redraws docs/figures/ from the fresh outputs, so the figures
# cannot drift from the code. The numbers quoted in the docs are checked by
# tests/docs/check_numbers.py (ctest entry docs.numbers), which reruns the same configs.
#   tools/refresh_docs.sh [BUILD_DIR]        (default build/; takes about a minute)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$src/build}")/bin/ntrailer
plot() { python3 "$src/tools/plot.py" "$@" --formats png; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fig=$src/docs/figures
run() { "$bin" run "$src/configs/$1.yaml" --out "$tmp/$(basename "$1")" > /dev/null; }
for c in paper/sim1 paper/sim2 paper/sim1-simplified paper/sim1-L105 paper/sim1-L095 paper/fig7 scale/n5 scale/n10; do
  run "$c"
done
for r in sim1 sim2 n5 n10; do
  plot fig4 "$tmp/$r" --out "$fig/$r-fig4"
  plot fig5 "$tmp/$r" --out "$fig/$r-fig5"
done
plot fig6 "$tmp/sim1" "$tmp/sim1-simplified" --labels "all filtered" "simplified" --out "$fig/fig6-left"
plot fig6 "$tmp/sim1" "$tmp/sim1-L105" "$tmp/sim1-L095" --labels "nominal" "L +5 %" "L -5 %" --out "$fig/fig6-right"
plot fig7 "$tmp/fig7" --out "$fig/fig7"
# The study figures are compare's own e_norm.png: Sim1 with every tracker, and with the β̇ estimators.
study() {  # study OUT FIGURE VARIANT...
  local out=$1 figure=$2; shift 2
  local args=(); for v in "$@"; do args+=(--variant "$v"); done
  "$bin" compare "$src/configs/paper/sim1.yaml" "${args[@]}" --out "$tmp/$out" > /dev/null 2>&1 || true
  cp "$tmp/$out/e_norm.png" "$fig/$figure"
}
tracker() { echo "$1: controller.tracker={plugin: $1}"; }
study trackers trackers-sim1.png "vfo" "$(tracker kanayama)" "$(tracker samson)" "$(tracker morin_samson)" \
  "$(tracker dfl)" "$(tracker tangent)"
est="controller.estimators="
study estimators estimators-sim1.png "zero: ${est}{plugin: zero}" \
  "simplified: ${est}[{plugin: filtered, params: {T_F: 0.05}}, {plugin: zero}, {plugin: zero}]" \
  "filtered 0.05: ${est}{plugin: filtered, params: {T_F: 0.05}}" \
  "filtered 0.02: ${est}{plugin: filtered, params: {T_F: 0.02}}" \
  "levant n1 L1 implicit: ${est}{plugin: levant, params: {order: 1, L: 1, discretisation: implicit}}" \
  "analytic sat 0.5: ${est}{plugin: analytic, params: {limit: 0.5}}" \
  "analytic (jack-knife): ${est}{plugin: analytic}"
echo "figures redrawn in $fig"
