#!/usr/bin/env python3
"""A figure of one run of the scenario suite (docs/scenarios.md): the reference path, the paths of
the last trailer and of the tractor, the swept area (the footprints every ~1/400 of the run, grey;
its area in the title is summary.json's swept_area)
and the vehicle's footprints at a few instants.

Usage: /usr/bin/python3 tools/scenario_figure.py RUN_DIR OUT.png [--ring 12.5,5.3]
  --ring R_OUT,R_IN draws the two circles about the origin (the EU turning circle's ring).
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot  # noqa: E402
import scenario_swept  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("out")
    ap.add_argument("--ring", default=None)
    a = ap.parse_args()
    plt = plot.import_matplotlib()
    from matplotlib.patches import Circle, Polygon
    run = plot.Run(a.run, need_config=True)
    lengths, _ = run.plant_geometry()
    step = scenario_swept.stride_of(run)
    fig, ax = plt.subplots(figsize=(7, 6))
    for r in scenario_swept.rectangles(run, lengths, range(0, len(run.t), step)):
        ax.add_patch(Polygon(r, closed=True, fc="0.85", ec="none", zorder=1))
    chains = [scenario_swept.chain(run, k, lengths) for k in range(0, len(run.t), step)]
    ax.plot(run.col("x_t"), run.col("y_t"), "g--", lw=1.2, label="reference (last trailer)", zorder=3)
    ax.plot(run.col("x_N"), run.col("y_N"), "r-", lw=1.0, label="last trailer", zorder=4)
    ax.plot([c[1][0][0] for c in chains], [c[1][0][1] for c in chains], "k-", lw=1.0, label="tractor", zorder=4)
    for k in np.linspace(0, len(run.t) - 1, 6).astype(int):
        for i, r in enumerate(scenario_swept.rectangles(run, lengths, [k])):
            ax.add_patch(Polygon(r, closed=True, fill=False, ec="k" if i == 0 else "r", lw=0.8, zorder=5))
    if a.ring:
        for radius in (float(v) for v in a.ring.split(",")):
            ax.add_patch(Circle((0, 0), radius, fill=False, ec="b", lw=1.0, ls=":", zorder=6))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{run.title()}: swept area {run.summary['swept_area']:.3g} m²")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()
