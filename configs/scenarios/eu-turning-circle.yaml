# EU turning circle (Regulation (EU) No 1230/2012, Annex I, Part C, taken over from Directive 97/27/EC;
# buses: UNECE R 107, Annex 4): the vehicle must drive a full 360° inside a ring of outer radius
# 12.50 m and inner radius 5.30 m. Full-size road train modelled as a standard 2-trailer
# (docs/scenarios.md, "Vehicles"): L_1 = L_2 = 5 m. The reference is the last trailer on a circle of
# R_2 = 7 m at 5 km/h; then R_1 = 8.60 m, R_0 = 9.95 m (R_{i-1}^2 = R_i^2 + L_i^2), and the swept
# ring of the 2.55 m wide bodies (tractor front 5.2 m ahead of its axle) is checked against
# 12.50/5.30 m by tests/cli/scenarios_test.sh. Exact as a unicycle: omega_t = v_t / R_2.
name: eu-turning-circle
description: "EU turning circle 12.50/5.30 m, 360 deg, full-size 2-trailer"
horizon: 31.7  # 2 pi R_2 / v_t = 31.67 s: one full turn
plant:
  model: standard
  lengths: [5.0, 5.0]
  footprint: {width: [2.55, 2.55, 2.55], front: [5.2, 4.5, 4.5], rear: [1.0, 2.0, 2.0]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  omega: 0.19841  # v_t / R_2
  v: 1.3889
  initial: {theta: pi/2, x: 7, y: 0}
controller:
  gains: [20, 5]
  folding_avoidance: true
  sample_period: 0.001
  tracker: {plugin: vfo, params: {k_a: 2, k_p: 1}}
  estimators: {plugin: filtered, params: {T_F: 0.05}}
simulation:
  integrator: rk4
  substeps: 4
  log_period: 0.01
