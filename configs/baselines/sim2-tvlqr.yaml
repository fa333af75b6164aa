# Sim2 of the paper with the TV-LQR baseline (docs/baselines.md), from the paper's start (outside its region:
# it jack-knifes, measured in the table); sim2-tvlqr-near.yaml starts 2 cm beside the reference.
name: sim2-tvlqr
description: "Paper Sim2 with TV-LQR"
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
  plugin: tvlqr
  sample_period: 0.001
  params: {stages: 100, stage_dt: 0.1, gain_period: 0.1}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
