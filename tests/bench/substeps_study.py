#!/usr/bin/env python3
"""RK4 substeps per controller sample against error (docs/performance.md, "Substeps study").

  substeps_study.py NTRAILER [CONFIG ...]     (default: configs/paper/sim1.yaml, sim2.yaml)

Runs every config with simulation.substeps = 1, 2, 4, 8, 16 and a reference with 256, and prints
per run the largest difference from the reference over the logged state (beta_i, theta_N, x_N, y_N of
timeseries.csv, every 10 ms), the largest relative difference of the summary metrics of size >= 1e-3,
and the run's wall time. RK4's global error goes as (h/substeps)^4: a halving of the step
should divide the error by 16 until the closed loop's rounding floor takes over.
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SUBSTEPS = [1, 2, 4, 8, 16]
REFERENCE = 256
STATE = re.compile(r"beta_\d+|theta_N|x_N|y_N")  # the plant state q of timeseries.csv


def run(binary, cfg, substeps, out):
    subprocess.run([binary, "run", cfg, "--out", out, "--set", f"simulation.substeps={substeps}"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as fh:
        summary = json.load(fh)
    with open(os.path.join(out, "timeseries.csv"), newline="") as fh:
        rows = list(csv.DictReader(fh))
    cols = [c for c in rows[0] if STATE.fullmatch(c)]
    return summary, {c: [float(r[c]) for r in rows] for c in cols}


def numbers(summary):
    out = {}
    for k, v in summary.items():
        if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in ("wall_s", "run_wall_s") \
                and not k.startswith("controller_step"):
            out[k] = float(v)
    return out


def main(binary, configs):
    with tempfile.TemporaryDirectory() as tmp:
        for cfg in configs:
            ref_summary, ref_state = run(binary, cfg, REFERENCE, os.path.join(tmp, "ref"))
            ref = numbers(ref_summary)
            print(f"\n{os.path.relpath(cfg, SRC)} (reference: {REFERENCE} substeps)")
            print("substeps | max |state - ref| | max rel metric diff (|m| >= 1e-3) | wall s")
            for k in SUBSTEPS:
                summary, state = run(binary, cfg, k, os.path.join(tmp, f"k{k}"))
                err = max(abs(a - b) for c in ref_state for a, b in zip(state[c], ref_state[c]))
                now = numbers(summary)
                rel = max((abs(now[m] - v) / abs(v) for m, v in ref.items() if abs(v) >= 1e-3 and m in now), default=0.0)
                print(f"{k:8d} | {err:17.2e} | {rel:34.2e} | {summary.get('wall_s', float('nan')):.3f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    cfgs = sys.argv[2:] or [os.path.join(SRC, "configs/paper", f) for f in ("sim1.yaml", "sim2.yaml")]
    main(sys.argv[1], cfgs)
