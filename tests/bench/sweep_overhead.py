#!/usr/bin/env python3
"""Sweep overhead: a 200-run × 0.5 s Sim2 sweep (`ntrailer sweep`, --jobs 1 and --jobs 2) against
one 100-s Sim2 `ntrailer run` (the same simulated time, default logging), interleaved --runs times.
Medians of wall time and CPU time (user + system of the process and its workers, from wait4) and
the ratios sweep / run; on a shared machine the CPU ratio is the one to read.

With --ceiling H, each repetition also runs the machine's own 2-job ceiling in the same window
(parallel_ceiling.py: one copy of `sim1_bare H` alone, then two started together; pick H so one copy
takes about as long as the 1-job sweep) and prints the 2-job speed-up beside it: the sweep's ratio
over the ceiling's is the program's share, the ceiling the machine's.

usage: tests/bench/sweep_overhead.py [--runs 7] [--ceiling H [--bare build/bin/sim1_bare]] [NTRAILER ...]
(several binaries: interleaved)
docs/performance.md, "Sweep overhead"; also `tests/bench/sweep_throughput.sh overhead`.
"""
import argparse
import os
import shutil
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from end_to_end import ROOT, quartiles, timed  # noqa: E402
from parallel_ceiling import run as copies  # noqa: E402

SIM2 = os.path.join(ROOT, "configs", "paper", "sim2.yaml")


def write_spec(folder, samples):
    """The sweep file of `samples` runs of 0.5 s of Sim2 (random plant.initial.x) in `folder`."""
    spec = os.path.join(folder, "sweep.yaml")
    with open(spec, "w") as f:
        f.write(f"base: {SIM2}\nname: overhead\nseed: 1\nsamples: {samples}\n"
                "random: {plant.initial.x: {uniform: [-0.1, 0.1]}}\nset: [horizon=0.5]\n")
    return spec


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ntrailer", nargs="*", default=[os.path.join(ROOT, "build", "bin", "ntrailer")])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--ceiling", metavar="H", help="also the machine's 2-job ceiling: sim1_bare H, interleaved")
    ap.add_argument("--bare", default=os.path.join(ROOT, "build", "bin", "sim1_bare"))
    a = ap.parse_args()
    ceiling = []  # 2 * wall(one copy) / wall(two copies), once per repetition
    bins = [os.path.realpath(b) for b in a.ntrailer]
    with tempfile.TemporaryDirectory() as tmp:
        spec = write_spec(tmp, a.samples)
        out = os.path.join(tmp, "out")
        commands = []
        for b in bins:
            commands.append((b, "run", [b, "run", SIM2, "--set", f"horizon={a.samples * 0.5:g}", "--out", out]))
            for j in (1, 2):
                commands.append((b, f"j{j}", [b, "sweep", spec, "--out", out, "--jobs", str(j), "--quiet"]))
        times = {(b, k): [] for b, k, _ in commands}
        for _ in range(a.runs):
            for b, k, c in commands:
                shutil.rmtree(out, ignore_errors=True)
                times[(b, k)].append(timed(c))
            if a.ceiling:
                ceiling.append(2 * copies([a.bare, a.ceiling], 1)[0] / copies([a.bare, a.ceiling], 2)[0])
    med = lambda xs, i: statistics.median(x[i] for x in xs)  # noqa: E731
    print(f"sweep overhead, {a.runs} interleaved repetitions (load average {os.getloadavg()[0]:.2f}, nproc {os.cpu_count()})")
    for b in bins:
        run = times[(b, "run")]
        print(f"  {b}\n    one {a.samples * 0.5:g}-s Sim2 run           wall {med(run, 0):6.3f} s   cpu {med(run, 1):6.3f} s")
        for j in (1, 2):
            t = times[(b, f"j{j}")]
            pairs = [x[1] / y[1] for x, y in zip(t, run)]
            print(f"    {a.samples} x 0.5 s sweep, {j} job{'s' if j > 1 else ' '}   wall {med(t, 0):6.3f} s   cpu {med(t, 1):6.3f} s"
                  f"   sweep/run: wall {med(t, 0) / med(run, 0):.2f}x, cpu {med(t, 1) / med(run, 1):.2f}x"
                  f" (per-pair cpu quartiles {quartiles(pairs)[0]:.2f}-{quartiles(pairs)[1]:.2f})")
        j1, j2 = times[(b, "j1")], times[(b, "j2")]
        print(f"    speed-up 2 jobs / 1 job: wall {med(j1, 0) / med(j2, 0):.2f}x, CPU of 2 jobs / 1 job {med(j2, 1) / med(j1, 1):.3f}")
        if ceiling:
            share = [x[0] / y[0] / c for x, y, c in zip(j1, j2, ceiling)]
            print(f"    the machine's ceiling (two copies of sim1_bare {a.ceiling} against one): {statistics.median(ceiling):.2f}x"
                  f" (quartiles {quartiles(ceiling)[0]:.2f}-{quartiles(ceiling)[1]:.2f}); the sweep's speed-up over it,"
                  f" per repetition: median {statistics.median(share):.2f} (quartiles {quartiles(share)[0]:.2f}-{quartiles(share)[1]:.2f})")


if __name__ == "__main__":
    main()
