# S-turn: the path of configs/references/waypoints-s-turn.yaml (left then right, 1 m sideways over
# 3 m), the paper's robot at 0.2 m/s.
name: s-turn
description: "S-turn through waypoints, paper's robot"
horizon: 29
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[0, 0], [1, 0], [2, 0.5], [3, 1], [4, 1], [5, 1]]
    speed: 0.2
    acceleration: 0.1
    lateral_acceleration: 0.1
controller:
  gains: [50, 20, 5]
  folding_avoidance: true
  sample_period: 0.001
  tracker: {plugin: vfo, params: {k_a: 2, k_p: 1}}
  estimators: {plugin: filtered, params: {T_F: 0.05}}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
