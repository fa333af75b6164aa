# N = 10 on the Sim1 reference with TV-LQR (finer stages: 250 x 0.04 s), from 2 cm beside it.
name: sim1-n10-tvlqr
description: "N = 10, Sim1 reference, TV-LQR"
horizon: 60
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]
  initial: {near_reference: {theta: 0.02, x: -0.02}}
reference:
  omega: {offset: 0.15, amplitude: 0.15, frequency: 0.3}
  v: -0.2
  initial: {theta: pi/2, x: -1, y: 0}
controller:
  plugin: tvlqr
  sample_period: 0.001
  params: {stages: 250, stage_dt: 0.04, gain_period: 0.04}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
