# The scenario suite (configs/scenarios/, docs/scenarios.md) x every tracker plugin as the LTPT of
# the cascade. Each scenario runs with its own SCM gains and estimators; only the tracker changes.
#   ./build/bin/ntrailer compare --spec configs/studies/scenarios.yaml --out results/scenarios
# Actuator limits (plant.actuator, from main) are not on this branch yet: the "limits on" half of the
# study is added as scenario entries with `set: ["plant.actuator={...}"]` once it is merged
# (docs/scenarios.md, "Suite status").
scenarios:
  - ../scenarios/eu-turning-circle.yaml
  - ../scenarios/low-speed-90-turn.yaml
  - ../scenarios/lane-change.yaml
  - ../scenarios/figure-eight.yaml
  - ../scenarios/s-turn.yaml
  - ../scenarios/headland-turn.yaml
  - ../scenarios/backward-folded.yaml
  - ../scenarios/reverse-docking.yaml
variants:
  - {label: vfo, set: ["controller.tracker={plugin: vfo}"]}
  - {label: kanayama, set: ["controller.tracker={plugin: kanayama}"]}
  - {label: samson, set: ["controller.tracker={plugin: samson}"]}
  - {label: morin_samson, set: ["controller.tracker={plugin: morin_samson}"]}
  - {label: dfl, set: ["controller.tracker={plugin: dfl}"]}
  - {label: tangent, set: ["controller.tracker={plugin: tangent}"]}
