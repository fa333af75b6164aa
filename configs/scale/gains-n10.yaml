# Gain search for the 10-trailer cascade (docs/scale.md): geometric gains k_i = k_N r^(N-i),
# k_N in {0.5, 1, 2}, r in {1.5, 2, 2.5, 3} (k_1 <= 300), two outer-loop speeds, two references, VFO.
# Every run jack-knifes; the working gains came from `ntrailer design` instead (docs/scale.md).
#   ./build/bin/ntrailer sweep configs/scale/gains-n10.yaml --out results/gains-n10
base: n10.yaml
name: gains-n10
seed: 2026
set: [horizon=40, "controller.estimators={plugin: zero}", "controller.tracker={plugin: vfo}"]
grid:
  reference.omega: [0.05, {offset: 0.15, amplitude: 0.15, frequency: 0.3}]
  controller.tracker.params: [{k_a: 2, k_p: 1}, {k_a: 0.5, k_p: 0.3}]
  controller.gains:
    - [19.222, 12.814, 8.543, 5.695, 3.797, 2.531, 1.688, 1.125, 0.75, 0.5]
    - [256.0, 128.0, 64.0, 32.0, 16.0, 8.0, 4.0, 2.0, 1.0, 0.5]
    - [38.443, 25.629, 17.086, 11.391, 7.594, 5.062, 3.375, 2.25, 1.5, 1.0]
    - [76.887, 51.258, 34.172, 22.781, 15.188, 10.125, 6.75, 4.5, 3.0, 2.0]
