#!/usr/bin/env python3
"""Speed-up of ntrailer.run in Python threads (the GIL is released while simulating), and the
per-run overhead of ntrailer.run (in memory) over the CLI's simulation time, for Sim1.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_threads.py [--runs 4] [--repeat 3]

Prints: the speed-up of 2 CLI processes at a time over 1 (what the machine allows: on a loaded
machine it is below 2 for reasons that are not Python's), wall time of RUNS Sim1 runs in 1 and 2
threads, the speed-up and the CPU/wall ratios (above 1 only when threads really run at once), and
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


def cli_processes(runs, parallel, out):
    """`runs` CLI runs of Sim1, `parallel` processes at a time: the machine's own speed-up."""
    for k in range(0, runs, parallel):
        procs = [subprocess.Popen([cli(), "run", CONFIG, "--out", os.path.join(out, str(i))],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for i in range(parallel)]
        for p in procs:
            p.wait()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--runs", type=int, default=4)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as out:
        serial = best(a.repeat, lambda: cli_processes(a.runs, 1, out))
        parallel = best(a.repeat, lambda: cli_processes(a.runs, 2, out))
    print(f"reference: {a.runs} CLI runs of Sim1, 1 vs 2 processes at a time: {serial:.3f} s vs {parallel:.3f} s, "
          f"speed-up {serial / parallel:.2f} (what the machine allows)")
    one, one_cpu = min(measured(a.repeat, lambda: in_threads(a.runs, 1)))
    two, two_cpu = min(measured(a.repeat, lambda: in_threads(a.runs, 2)))
    # CPU time over wall time: above 1 only if the threads really ran at once (a held GIL keeps it <= 1),
    # whatever else the machine runs; the wall-clock speed-up needs two idle cores.
    print(f"{a.runs} Sim1 runs: 1 thread {one:.3f} s, 2 threads {two:.3f} s, speed-up {one / two:.2f}, "
          f"CPU/wall {one_cpu / one:.2f} with 1 thread, {two_cpu / two:.2f} with 2 (cores: {os.cpu_count()}, load {os.getloadavg()[0]:.1f})")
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
