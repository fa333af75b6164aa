# 10 trailers in backward motion on a circle of radius 4 m (omega_t = 0.05 rad/s, v_t = -0.2 m/s), the
# vehicle starting with beta = beta_t(0) (flatness), 2 cm beside and 0.02 rad off the reference.
# Gains: an LQR design on the straight-line linearisation realised in the cascade (docs/scale.md):
#   ./build/bin/ntrailer design configs/scale/n10.yaml --q 100
# Kanayama as the LTPT (VFO cannot realise the design's complex outer poles); beta_dot_d := 0, exact on a
# circle (beta_t constant), as in the paper's Sim2. Local decay rate (ntrailer stability): 0.124 1/s.
name: n10
description: "10-trailer backward tracking of a 4 m circle, LQR-designed cascade gains"
horizon: 200
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25]
  initial: {near_reference: {theta: 0.02, x: -0.02}}
reference:
  omega: 0.05
  v: -0.2
  initial: {theta: pi/2, x: -1, y: 0}
controller:
  gains: [26.1464, 10.6879, 6.21791, 4.17089, 3.01271, 2.27079, 1.75406, 1.37058, 1.06912, 0.812305]
  sample_period: 0.001
  tracker: {plugin: kanayama, params: {k_x: 1, k_y: 0.199936, k_theta: 0.66321}}
  estimators: {plugin: zero}   # every module
simulation:
  log_period: 0.01
