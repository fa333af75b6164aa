# How tight a circle the 10-trailer design of n10.yaml tracks backward (docs/scale.md): radius
# r_t = 0.2/omega_t from infinity (a line) down to 1 m. Compare with `ntrailer stability` per omega.
#   ./build/bin/ntrailer sweep configs/scale/n10-radius.yaml --out results/n10-radius
base: n10.yaml
name: n10-radius
seed: 2026
grid:
  reference.omega: [0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2]
