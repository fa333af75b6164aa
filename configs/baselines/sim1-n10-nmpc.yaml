# N = 10 on the Sim1 reference (where the cascade jack-knifes, docs/scale.md) with NMPC, from 2 cm beside it.
name: sim1-n10-nmpc
description: "N = 10, Sim1 reference, NMPC"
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
  plugin: nmpc
  sample_period: 0.001
  params: {update_period: 0.02, stages: 20, stage_dt: 0.1, terminal_stages: 100, omega_max: 2, v_max: 1, beta_max: 2.6}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
