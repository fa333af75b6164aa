# The whole-vehicle baselines (docs/baselines.md) beside the cascade on the paper's runs and the
# scenario suite (configs/scenarios/, docs/scenarios.md), without and with the study's actuator
# limits (plant.actuator, as configs/studies/scenarios.yaml). Each scenario's cascade is its own
# config (VFO + its SCM gains and estimators); nmpc and tvlqr replace the whole controller. The
# NMPC's own input bounds are raised to 10 rad/s, 5 m/s (the largest limits of the study), so that
# with limits on plant.actuator's bounds are the ones it plans within.
#   ./build/bin/ntrailer compare --spec configs/studies/baselines.yaml --out results/baselines
scenarios:
  - ../paper/sim1.yaml
  - ../paper/sim2.yaml
  - ../scenarios/eu-turning-circle.yaml
  - ../scenarios/low-speed-90-turn.yaml
  - ../scenarios/lane-change.yaml
  - ../scenarios/figure-eight.yaml
  - ../scenarios/s-turn.yaml
  - ../scenarios/headland-turn.yaml
  - ../scenarios/backward-folded.yaml
  - ../scenarios/reverse-docking.yaml
  - {config: ../paper/sim2.yaml, label: sim2-limits, set: ["plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}"]}
  - {config: ../scenarios/eu-turning-circle.yaml, label: eu-turning-circle-limits, set: ["plant.actuator={v_max: 5, omega_max: 1, v_rate_max: 2, omega_rate_max: 2}"]}
  - {config: ../scenarios/low-speed-90-turn.yaml, label: low-speed-90-turn-limits, set: ["plant.actuator={v_max: 5, omega_max: 1, v_rate_max: 2, omega_rate_max: 2}"]}
  - {config: ../scenarios/lane-change.yaml, label: lane-change-limits, set: ["plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}"]}
  - {config: ../scenarios/figure-eight.yaml, label: figure-eight-limits, set: ["plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}"]}
  - {config: ../scenarios/s-turn.yaml, label: s-turn-limits, set: ["plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}"]}
  - {config: ../scenarios/headland-turn.yaml, label: headland-turn-limits, set: ["plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}"]}
variants:
  - {label: cascade, set: []}
  - {label: nmpc, set: ["controller={plugin: nmpc, sample_period: 0.001, params: {omega_max: 10, v_max: 5}}"]}
  - {label: tvlqr, set: ["controller={plugin: tvlqr, sample_period: 0.001}"]}
