# Sim1 of the paper with the TV-LQR baseline (docs/baselines.md). A linear law is local: from the paper's
# start (1 m and pi/2 off in Sim2, beta_t(0) != 0 in Sim1) it may not converge -- see the table.
name: sim1-tvlqr
description: "Paper Sim1 with TV-LQR"
horizon: 60
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  initial: {beta: [0, 0, 0], theta: pi/2, x: 0, y: 0}
reference:
  omega: {offset: 0.15, amplitude: 0.15, frequency: 0.3}   # ω_t = 0.15 (1 + sin 0.3τ)
  v: -0.2
  initial: {theta: pi/2, x: -1, y: 0}
controller:
  plugin: tvlqr
  sample_period: 0.001
  params: {stages: 100, stage_dt: 0.1, gain_period: 0.1}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
