#!/usr/bin/env python3
"""A sweep from Python (ntrailer.sweep) against the same sweep run by the CLI (ntrailer sweep).

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_sweep.py [--runs 200] [--horizon 1] [--jobs 2]

ntrailer.sweep runs the CLI in a child process and reads runs.csv back: the difference is the
reading (and the process start), printed per run.
"""

import argparse
import os
import subprocess
import tempfile
import time

import ntrailer
from ntrailer.batch import cli


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--runs", type=int, default=200)
    p.add_argument("--horizon", type=float, default=1.0)
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    spec = {"base": os.path.abspath("configs/paper/sim2.yaml"), "name": "bench", "set": [f"horizon={a.horizon:g}"],
            "grid": {"controller.gains.0": [20 + 0.1 * k for k in range(a.runs)]}}
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "bench.yaml")
        with open(path, "w") as f:
            f.write(ntrailer._ntrailer.yaml_text(spec, False))
        start = time.perf_counter()
        subprocess.run([cli(), "sweep", path, "--out", os.path.join(folder, "cli"), "--jobs", str(a.jobs)],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        t_cli = time.perf_counter() - start
        start = time.perf_counter()
        table = ntrailer.sweep(spec, jobs=a.jobs, progress=False, as_pandas=False)
        t_py = time.perf_counter() - start
    assert table.rows == a.runs
    print(f"{a.runs}-run sweep (Sim2, horizon {a.horizon:g} s, {a.jobs} jobs): CLI {t_cli:.2f} s, "
          f"ntrailer.sweep {t_py:.2f} s ({(t_py - t_cli) / a.runs * 1e3:+.2f} ms per run; "
          f"load {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
