# A Monte Carlo study of Sim1 (issue 14, goal 4): 1,000 random starts around the paper's, 20 s each,
# every run's summary in results/monte_carlo_sim1/. The runs differ only in plant.initial, so with
#   ./build/bin/ntrailer sweep configs/studies/monte_carlo_sim1.yaml --lanes auto
# they run 4 at a time in the SIMD lanes of one simulation (docs/performance.md, "SIMD lanes").
base: ../paper/sim1.yaml
name: monte_carlo_sim1
seed: 14
samples: 1000
set: [horizon=20]
random:
  plant.initial.beta.0: {uniform: [-0.4, 0.4]}
  plant.initial.beta.1: {uniform: [-0.4, 0.4]}
  plant.initial.beta.2: {uniform: [-0.4, 0.4]}
  plant.initial.theta: {uniform: [1.07, 2.07]}
  plant.initial.x: {uniform: [-0.5, 0.5]}
  plant.initial.y: {uniform: [-0.5, 0.5]}
success: {below: 1e-3, field: e_norm_tail_max}
