"""A gain × T_F study for two trackers: Sim2 (β̇_d1 filtered with time constant T_F, β̇_d2,3 := 0)
swept over the SCM gains — k_1 and k_2 = 0.4·k_1 varied together (a zipped axis, the paper's
ratio 50 : 20) — and T_F, for the VFO and the Kanayama tracker (the tracker block gridded: one
sweep, with the columns controller.tracker.plugin and controller.tracker.params.*); a heat map of
log10 max‖ē‖ over the last quarter of the horizon per tracker. Writes heatmap.png into --out."""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import ntrailer

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default="results/gain-tf")
parser.add_argument("--quick", action="store_true", help="a 3 x 3 grid on a 4 s horizon (CI)")
parser.add_argument("--jobs", type=int)
args = parser.parse_args()

gains = [20, 50, 80] if args.quick else [10, 20, 35, 50, 65, 80]
time_constants = [0.02, 0.05, 0.2] if args.quick else [0.01, 0.02, 0.05, 0.1, 0.2, 0.5]
horizon = 4 if args.quick else 60
trackers = [{"plugin": "vfo", "params": {"k_a": 2, "k_p": 1}}, {"plugin": "kanayama"}]

table = ntrailer.sweep({
    "base": "configs/paper/sim2.yaml", "name": "gain-tf", "set": [f"horizon={horizon}"],
    "grid": {"controller.tracker": trackers,
             "gain": {"zip": {"controller.gains.0": gains, "controller.gains.1": [0.4 * g for g in gains]}},
             "controller.estimators.0.params.T_F": time_constants},
}, jobs=args.jobs, out=args.out, as_pandas=False)

fig, axes = plt.subplots(1, len(trackers), figsize=(5.2 * len(trackers), 4.2), squeeze=False)
for ax, block in zip(axes[0], trackers):
    name = block["plugin"]
    # One row per grid point; the parameter columns are numbers, the tracker's name is text.
    mine = table["controller.tracker.plugin"] == name
    k1, tf = table["controller.gains.0"][mine], table["controller.estimators.0.params.T_F"][mine]
    tail = np.where(table["status"][mine] == "ok", table["e_norm_tail_max"][mine], np.nan)
    grid = np.array([[tail[(k1 == g) & (tf == t)][0] for g in gains] for t in time_constants])
    image = ax.imshow(np.log10(grid), origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(range(len(gains)), [f"{g:g}\n({0.4 * g:g})" for g in gains])
    ax.set_yticks(range(len(time_constants)), [f"{t:g}" for t in time_constants])
    ax.set_xlabel("$k_1$ ($k_2 = 0.4 k_1$)")
    ax.set_ylabel("$T_F$ [s]")
    ax.set_title(f"{name}: log10 max‖ē‖ (last quarter)")
    fig.colorbar(image, ax=ax)
    best = np.unravel_index(np.nanargmin(grid), grid.shape)
    print(f"{name}: best k_1 = {gains[best[1]]:g}, T_F = {time_constants[best[0]]:g}: {grid[best]:.3e}")
fig.tight_layout()
fig.savefig(os.path.join(args.out, "heatmap.png"), dpi=110)
print(f"wrote {os.path.join(args.out, 'heatmap.png')}")
