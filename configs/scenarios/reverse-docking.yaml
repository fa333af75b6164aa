# Reverse docking into a bay with one cusp: forward past the bay on a straight line, stop with the
# chain straight, then backward into it (the bay is 0.5 m deep, at right angles to the approach).
# The paper's robot at 0.15 m/s. The cascade passes the cusp on the path clock (docs/references.md,
# "Gear changes"): the cusp at 26.2 s, the final stop in the bay at 49.0 s.
name: reverse-docking
description: "Reverse docking into a bay with one cusp, paper's robot"
horizon: 50
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[-1.5, 0], [-0.75, 0], [0, 0], [0.75, 0], [1.5, 0], [2.25, 0], [1.5, 0], [0.8, -0.05], [0.3, -0.35], [0.05, -0.8], [0, -1.3]]
    cusps: [[5]]
    speed: 0.15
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
