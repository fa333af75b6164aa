# Sim1 of the paper (Section 4) with the NMPC baseline (docs/baselines.md): real-time iteration every
# 20 ms, 2 s horizon (20 x 0.1 s) + LQ terminal cost, |omega_0| <= 2 rad/s, |v_0| <= 1 m/s, |beta_i| <= 2.6 rad.
name: sim1-nmpc
description: "Paper Sim1 with NMPC (RTI, 20 ms)"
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
  plugin: nmpc
  sample_period: 0.001
  params: {update_period: 0.02, stages: 20, stage_dt: 0.1, terminal_stages: 100, omega_max: 2, v_max: 1, beta_max: 2.6}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
