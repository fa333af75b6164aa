"""A tracker prototyped in Python (vfo_tracker.py: VFO's law) compared with the C++ VFO plugin on
Sim1: the same time series to rounding, with the filtered and with the analytic (exact, Jet) β̇
estimator, and what the Python law costs per controller step. Writes python_tracker.png."""
import argparse
import os
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import ntrailer

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vfo_tracker import PyVfo  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--out", default="results/python-tracker")
parser.add_argument("--quick", action="store_true", help="a 5 s horizon (CI)")
args = parser.parse_args()
horizon = 5 if args.quick else 60


def timed(**kw):
    start = time.perf_counter()
    r = ntrailer.run("configs/paper/sim1.yaml", **kw)
    return r, time.perf_counter() - start


fig, ax = plt.subplots(figsize=(7, 4))
# The analytic (exact) β̇ saturated at 0.5 rad/s (docs/estimators.md: unsaturated it jack-knifes Sim1).
estimators = {"filtered": {"plugin": "filtered"}, "analytic": {"plugin": "analytic", "params": {"limit": 0.5}}}
for estimator, block in estimators.items():
    sets = {"horizon": horizon, "controller.estimators": block}
    cpp, t_cpp = timed(set=sets)
    py, t_py = timed(set=sets, tracker=PyVfo(k_a=2, k_p=1))
    diff = max(float(np.max(np.abs(py.timeseries[k] - cpp.timeseries[k]))) for k in cpp.timeseries)
    steps = cpp.summary["steps"]
    print(f"{estimator:9s}: max |Python - C++| over every column = {diff:.1e}; "
          f"run {t_cpp * 1e3:.0f} ms (C++) vs {t_py * 1e3:.0f} ms (Python), "
          f"+{(t_py - t_cpp) / steps * 1e6:.1f} us per step")
    assert diff <= 1e-12, "the Python law should reproduce the C++ one"
    ax.semilogy(cpp.timeseries["t"], cpp.timeseries["e_norm"], label=f"C++ VFO, {estimator}")
    ax.semilogy(py.timeseries["t"], py.timeseries["e_norm"], ls="--", label=f"Python VFO, {estimator}")
ax.set_xlabel("τ [s]")
ax.set_ylabel("‖ē(τ)‖")
ax.legend()
ax.grid(True, which="both", lw=0.3)
os.makedirs(args.out, exist_ok=True)
fig.savefig(os.path.join(args.out, "python_tracker.png"), dpi=110)
