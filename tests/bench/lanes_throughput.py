#!/usr/bin/env python3
"""Monte Carlo in SIMD lanes (issue 14, goal 4): the 1,000-run Sim1 Monte Carlo of
configs/studies/monte_carlo_sim1.yaml (random starts, 20 s each) swept at --jobs 1 with --lanes 1
(scalar) and --lanes 4, interleaved --runs times, each into a fresh folder. Reports the medians
(and quartiles) of wall and CPU time (user + system of the process and its worker, from wait4),
the runs per core-second and the ratio lanes / scalar; on a shared machine read the CPU figures.

usage: tests/bench/lanes_throughput.py [--runs 3] [--samples 1000] [NTRAILER]
docs/performance.md, "SIMD lanes".
"""
import argparse
import os
import shutil
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from end_to_end import ROOT, quartiles, timed  # noqa: E402

SPEC = os.path.join(ROOT, "configs", "studies", "monte_carlo_sim1.yaml")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ntrailer", nargs="?", default=os.path.join(ROOT, "build", "bin", "ntrailer"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--samples", type=int, default=1000, help="runs of the Monte Carlo (the spec's: 1000)")
    a = ap.parse_args()
    b = os.path.realpath(a.ntrailer)
    with tempfile.TemporaryDirectory() as tmp:
        spec = os.path.join(tmp, "mc.yaml")
        with open(SPEC) as f:
            text = f.read().replace("base: ../paper/", f"base: {ROOT}/configs/paper/")
        with open(spec, "w") as f:
            f.write(text.replace("samples: 1000", f"samples: {a.samples}"))
        out = os.path.join(tmp, "out")
        times = {"1": [], "4": []}
        for _ in range(a.runs):
            for lanes in ("1", "4"):
                shutil.rmtree(out, ignore_errors=True)
                times[lanes].append(timed([b, "sweep", spec, "--out", out, "--jobs", "1", "--quiet", "--lanes", lanes]))
    med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in times.items()}
    print(f"{a.samples}-run Sim1 Monte Carlo (20 s each), --jobs 1, {a.runs} interleaved pairs; medians (quartiles)")
    print("| lanes | wall s | CPU s | runs per core-second |\n|---|---|---|---|")
    for k, v in times.items():
        ql, qh = quartiles([c for _, c in v])
        print(f"| {k} | {med[k][0]:.2f} | {med[k][1]:.2f} ({ql:.2f}–{qh:.2f}) | {a.samples / med[k][1]:.0f} |")
    print(f"lanes 4 / scalar: {med['1'][1] / med['4'][1]:.2f}x runs per core-second "
          f"({med['1'][0] / med['4'][0]:.2f}x wall)")


if __name__ == "__main__":
    main()
