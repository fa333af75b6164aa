# Backward along a straight line from a folded chain: the paper's robot reverses along the x axis
# (unicycle reference omega_t = 0, v_t = -0.2 m/s; exact) starting with its joints folded
# (the last joint at beta_3 = 0.8 rad, 46°; the last trailer on the line).
name: backward-folded
description: "Backward along a straight line from folded joints, paper's robot"
horizon: 30
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {beta: [0, 0, 0.8], theta: pi, x: 0, y: 0}
reference:
  omega: 0
  v: -0.2
  initial: {theta: pi, x: 0, y: 0}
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
