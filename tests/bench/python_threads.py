#!/usr/bin/env python3
"""Speed-up of ntrailer.run in Python threads (the GIL is released while simulating), and the
per-run overhead of ntrailer.run (in memory) over the CLI's simulation time, for Sim1.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_threads.py [--runs 4] [--repeat 3]

Prints: wall time of RUNS Sim1 runs one after the other and in 1, 2 threads, the speed-up, and
for one run: ntrailer.run's wall time, the simulation's own wall_s (the summary's) and the CLI's
`ntrailer run` wall time (process start, file output included). Numbers are the best of --repeat.
"""

import argparse
import os
import subprocess
import tempfile
import threading
import time

import ntrailer
from ntrailer.batch import cli

CONFIG = "configs/paper/sim1.yaml"


def best(repeat, f):
    return min(measured(repeat, f))[0]


def measured(repeat, f):
    """[(wall s, process CPU s)] of `repeat` calls."""
    out = []
    for _ in range(repeat):
        start, cpu = time.perf_counter(), time.process_time()
        f()
        out.append((time.perf_counter() - start, time.process_time() - cpu))
    return out


def in_threads(runs, threads):
    def work(share):
        for _ in range(share):
            ntrailer.run(CONFIG)
    pool = [threading.Thread(target=work, args=(runs // threads,)) for _ in range(threads)]
    for t in pool:
        t.start()
    for t in pool:
        t.join()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--runs", type=int, default=4)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    one = best(a.repeat, lambda: in_threads(a.runs, 1))
    two, two_cpu = min(measured(a.repeat, lambda: in_threads(a.runs, 2)))
    # CPU time over wall time: above 1 only if the threads really ran at once (a held GIL keeps it <= 1),
    # whatever else the machine runs; the wall-clock speed-up needs two idle cores.
    print(f"{a.runs} Sim1 runs: 1 thread {one:.3f} s, 2 threads {two:.3f} s, speed-up {one / two:.2f}, "
          f"CPU/wall with 2 threads {two_cpu / two:.2f} (cores: {os.cpu_count()}, load {os.getloadavg()[0]:.1f})")
    walls = []
    run = best(a.repeat, lambda: walls.append(ntrailer.run(CONFIG).summary["wall_s"]))
    sim = min(walls)
    with tempfile.TemporaryDirectory() as out:
        cli_run = best(a.repeat, lambda: subprocess.run([cli(), "run", CONFIG, "--out", out], check=True,
                                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    print(f"one Sim1 run: ntrailer.run {run * 1e3:.1f} ms, its simulation (wall_s) {sim * 1e3:.1f} ms, "
          f"overhead {(run - sim) * 1e3:.1f} ms = {100 * (run - sim) / sim:.1f} %; "
          f"CLI `ntrailer run` {cli_run * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
