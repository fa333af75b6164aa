# Single lane change, geometric: one lane (3.50 m) to the left over 30 m, the paper's robot at the
# scale 1/20 of the full-size vehicle (L = 5 m -> 0.25 m): 0.175 m over 1.5 m, at 0.2 m/s.
name: lane-change
description: "Single lane change (3.5 m over 30 m, scaled 1/20), paper's robot"
horizon: 25
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[0, 0], [0.75, 0], [1.5, 0], [2.0, 0.025], [2.25, 0.0875], [2.5, 0.15], [3.0, 0.175], [3.75, 0.175], [4.5, 0.175]]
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
