# The paper's robot (N = 3, L_i = 0.25 m) drives forward along an S-turn through waypoints
# (plugin `waypoints`, docs/references.md): a C² spline driven at 0.2 m/s. The horizon ends while the
# reference slows down to its stop (at 27.5 s): at v_t = 0 the cascade's β_d is singular (Remark 1).
name: waypoints-s-turn
description: "Waypoint S-turn, forward, paper's robot (N = 3, L = 0.25 m)"
horizon: 26
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[0, 0], [1, 0], [2, 0.5], [3, 1], [4, 1], [5, 1]]
    speed: 0.2
    acceleration: 0.1
    lateral_acceleration: 0.1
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
