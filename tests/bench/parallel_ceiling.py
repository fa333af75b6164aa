#!/usr/bin/env python3
"""The machine's own ceiling for 2 jobs: two independent copies of one CPU-bound process against one.

  parallel_ceiling.py [--reps 15] [--bare build/bin/sim1_bare] HORIZON_S [HORIZON_S ...]

For each horizon (seconds of Sim1 in the bare loop, `sim1_bare HORIZON_S`: no output, no shared
state, nothing to wait for), alternately: one copy alone, then two copies started together. Prints
the throughput ratio 2 * wall(one) / wall(two) and the CPU time per copy (from wait4) with two
against alone: median, quartiles, min and max. A ratio below 2 here is the machine's (vCPU
scheduling, shared core resources), not a program's; docs/performance.md, "Sweep overhead".
"""
import argparse
import os
import statistics
import subprocess
import time


def run(cmd, copies):
    t0 = time.perf_counter()
    procs = [subprocess.Popen(cmd, stdout=subprocess.DEVNULL) for _ in range(copies)]
    cpu = 0.0
    for p in procs:
        _, _, ru = os.wait4(p.pid, 0)
        cpu += ru.ru_utime + ru.ru_stime
    return time.perf_counter() - t0, cpu / copies


def describe(values):
    v = sorted(values)
    return (f"median {statistics.median(v):.3f}  quartiles {v[len(v) // 4]:.3f}-{v[3 * len(v) // 4]:.3f}"
            f"  min {v[0]:.3f}  max {v[-1]:.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reps", type=int, default=15)
    ap.add_argument("--bare", default="build/bin/sim1_bare")
    ap.add_argument("horizons", nargs="+")
    a = ap.parse_args()
    print(f"two copies against one, {a.reps} alternations each (load average {os.getloadavg()[0]:.2f}, "
          f"nproc {os.cpu_count()})")
    for h in a.horizons:
        cmd = [a.bare, h]
        pairs = []
        for _ in range(a.reps):
            w1, c1 = run(cmd, 1)
            w2, c2 = run(cmd, 2)
            pairs.append((2 * w1 / w2, c2 / c1, w1))
        print(f"  horizon {h} s (one copy {statistics.median(p[2] for p in pairs) * 1e3:.0f} ms wall)")
        print(f"    throughput, two / one      {describe(p[0] for p in pairs)}")
        print(f"    CPU per copy, two / alone  {describe(p[1] for p in pairs)}")


if __name__ == "__main__":
    main()
