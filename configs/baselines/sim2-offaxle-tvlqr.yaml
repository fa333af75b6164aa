# Sim2 of the paper (Section 4) on Fig. 7's off-axle plant (0.01 m hitch offsets, no noise) with the
# TV-LQR linearised along the off-axle chain's reference (docs/baselines.md, "Off-axle hitching"),
# from 2 cm and 0.02 rad beside the reference (a linear law is local, as sim2-tvlqr-near.yaml);
# `--set controller.params.off_axle=false`: the standard-model TV-LQR on the same plant (the test
# Tvlqr.OffAxleModelTracksAnOffAxlePlantBetter).
name: sim2-offaxle-tvlqr
description: "Paper Sim2 on the off-axle plant (0.01 m) with the off-axle TV-LQR, near start"
horizon: 60
plant:
  model: off_axle
  lengths: [0.25, 0.25, 0.25]
  hitch_offsets: [0.01, 0.01, 0.01]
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
