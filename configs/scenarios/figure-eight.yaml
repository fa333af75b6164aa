# Figure-eight: the lemniscate of Bernoulli r^2 = a^2 cos 2phi, a = 1.5 m (tightest radius a/3 = 0.5 m
# at the tips), 40 waypoints from the crossing point, once round; the paper's robot at 0.2 m/s.
name: figure-eight
description: "Lemniscate of Bernoulli a = 1.5 m, paper's robot"
horizon: 42
plant:
  model: standard
  lengths: [0.25, 0.25, 0.25]
  footprint: {width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}  # docs/scenarios.md, Vehicles
  initial: {near_reference: {x: 0}}
reference:
  plugin: waypoints
  params:
    points: [[0.0000, 0.0000], [-0.1188, -0.1173], [-0.2434, -0.2315], [-0.3796, -0.3382], [-0.5329, -0.4311], [-0.7071, -0.5000], [-0.9019, -0.5301], [-1.1081, -0.5031], [-1.3022, -0.4024], [-1.4461, -0.2262], [-1.5000, -0.0000], [-1.4461, 0.2262], [-1.3022, 0.4024], [-1.1081, 0.5031], [-0.9019, 0.5301], [-0.7071, 0.5000], [-0.5329, 0.4311], [-0.3796, 0.3382], [-0.2434, 0.2315], [-0.1188, 0.1173], [-0.0000, 0.0000], [0.1188, -0.1173], [0.2434, -0.2315], [0.3796, -0.3382], [0.5329, -0.4311], [0.7071, -0.5000], [0.9019, -0.5301], [1.1081, -0.5031], [1.3022, -0.4024], [1.4461, -0.2262], [1.5000, -0.0000], [1.4461, 0.2262], [1.3022, 0.4024], [1.1081, 0.5031], [0.9019, 0.5301], [0.7071, 0.5000], [0.5329, 0.4311], [0.3796, 0.3382], [0.2434, 0.2315], [0.1188, 0.1173], [0.0000, 0.0000]]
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
