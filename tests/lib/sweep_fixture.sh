# Shared by the batch tests (tests/cli/sweep_test.sh, tests/cluster/slurm_test.sh); needs $src.
# strip FILE: runs.csv without the timing columns (the only ones that differ between identical runs)
strip() { [ -f "$1" ] || { echo "MISSING $1"; return; }; /usr/bin/python3 -c 'import csv,sys
r=list(csv.reader(open(sys.argv[1]))); t={"wall_s","controller_step_median_s","controller_step_max_s"}
i={j for j,c in enumerate(r[0]) if c in t}
for row in r: print(",".join(c for j,c in enumerate(row) if j not in i))' "$1"; }
# sim2_sweep FILE NAME SEED SAMPLES SETS: Sim2 over two gains k_3 and random starts (x, theta)
sim2_sweep() {
  cat > "$1" <<EOT
base: $src/configs/paper/sim2.yaml
name: $2
seed: $3
samples: $4
grid: {controller.gains.2: [4, 6]}
random:
  plant.initial.x: {uniform: [-0.2, 0.2]}
  plant.initial.theta: {normal: [3.14159, 0.1]}
set: [$5]
EOT
}
