# Sim2 reference with the TV-LQR baseline, starting 2 cm and 0.02 rad beside the feasible reference.
name: sim2-tvlqr-near
description: "Sim2 reference with TV-LQR, near start"
horizon: 60
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  initial: {near_reference: {theta: 0.02, x: -0.02}}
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
