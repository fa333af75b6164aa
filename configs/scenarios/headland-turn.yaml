# Headland (omega) turn: up one pass, a bulb out to the left and round, down the adjacent pass
# 0.3 m over (a working width below the vehicle's turning diameter, so the turn needs the bulb).
# The paper's robot at 0.2 m/s.
name: headland-turn
description: "Headland omega turn into the adjacent pass, paper's robot"
horizon: 53
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[0, -2], [0, -1], [0, 0], [-0.3, 0.6], [-0.2, 1.2], [0.15, 1.45], [0.5, 1.2], [0.6, 0.6], [0.3, 0], [0.3, -1], [0.3, -2]]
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
