# Sim2 of the paper (Section 4) with the NMPC baseline (docs/baselines.md), from the paper's start.
name: sim2-nmpc
description: "Paper Sim2 with NMPC (RTI, 20 ms)"
horizon: 60
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  initial: {beta: [0, 0, 0], theta: pi, x: 0, y: 0}
reference:
  omega: 0.15
  v: -0.2
  initial: {theta: pi/2, x: -1, y: 0}
controller:
  plugin: nmpc
  sample_period: 0.001
  params: {update_period: 0.02, stages: 20, stage_dt: 0.1, terminal_stages: 100, omega_max: 2, v_max: 1, beta_max: 2.6}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
