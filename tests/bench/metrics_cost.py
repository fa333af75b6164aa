#!/usr/bin/env python3
"""What the scenario metrics cost a run (docs/performance.md, "Scenario metrics"): several `ntrailer`
binaries run interleaved, one process at a time, on the runs of that section; per binary and run the
median CPU time (user + system of the child, from wait4), wall time, user and system time and minor
page faults (the first touches of fresh memory, ≈ 9 µs each on this virtual machine), each with its
interquartile range over --runs repetitions. The metrics' cost of a binary is its median over the first binary's (give first a
build without the metrics: tests/bench/no_metrics.patch, which also leaves the writer thread's
off-tracking and swept path out). A binary given as BINARY@LIBDIR runs with
LD_LIBRARY_PATH=LIBDIR (ahead of its RUNPATH): another build's libntrailer_core.so, e.g. the one
without the observers, under a binary of the same commit, when only that library was rebuilt. A
binary given as BINARY+KEY=VALUE (repeatable, after any @LIBDIR) runs the runs with a footprint with
those --set overrides too, e.g. `build/bin/ntrailer+plant.footprint.tolerance=0.002`.

usage: tests/bench/metrics_cost.py [--runs 15] [--case K ...] [--suite] [--sweep N] NONE_BINARY BINARY[+KEY=VALUE...] [BINARY ...]
  --case K: only the K-th run (0 … 3, in the order of runs()), repeatable
  --suite: the scenario suite's configs (configs/scenarios/*.yaml, as shipped) instead of runs()
  --sweep N: each measurement is one `ntrailer sweep` of N runs of the config (`samples: N`, one
    job, no run kept) instead of one `ntrailer run`: how a study runs them, on one thread and
    without timeseries.csv (output.writer_thread is off in sweeps; app/batch/worker.cpp), so the
    metrics' share of the CPU time is larger than in `ntrailer run`, whose rows are part of the run
"""
import argparse
import glob
import json
import re
import shutil
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from end_to_end import measured, quartiles  # noqa: E402

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SIM1 = os.path.join(ROOT, "configs", "paper", "sim1.yaml")
ROBOT = "{width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}"
CIRCLE = """name: circle-n1
horizon: 45
plant: {lengths: [0.25], initial: {near_reference: {theta: 0, x: 0, y: 0}}}
reference: {omega: 0.15, v: 0.2}
controller: {gains: [2], sample_period: 0.001, tracker: {plugin: vfo, params: {k_a: 0.5, k_p: 0.3}},
             estimators: {plugin: filtered, params: {T_F: 0.5}}}
simulation: {log_period: 0.01}
"""


def runs(tmp):
    """(label, config, --set overrides) of the measured runs."""
    circle = os.path.join(tmp, "circle.yaml")
    with open(circle, "w") as f:
        f.write(CIRCLE)
    fp2 = "plant.footprint={width: [0.15, 0.15], front: [0.2, 0.2], rear: [0.05, 0.05]}"
    return [("sim1 (N = 3, 60 s)", SIM1, []),
            ("steady circle N = 1, 45 s", circle, []),
            ("the same with plant.footprint", circle, [fp2]),
            ("sim1 with the robot's plant.footprint", SIM1, ["plant.footprint=" + ROBOT])]


def suite():
    """(label, config, --set overrides) of every configs/scenarios/*.yaml as shipped: their own
    footprints, so a binary's +KEY=VALUE overrides apply to each."""
    configs = sorted(glob.glob(os.path.join(ROOT, "configs", "scenarios", "*.yaml")))
    return [(os.path.basename(c)[:-5], c, []) for c in configs]


def footprint_sets(binary, sets, has_footprint=None):
    """(BINARY[@LIBDIR], the --set overrides of one run): the binary's own +KEY=VALUE overrides
    (module docstring) added to a run with a footprint (one set in `sets`, unless told)."""
    spec, *extra = re.split(r"\+(?=[\w.]+=)", binary)  # a + before KEY=: not one in a path or in 1e+3
    if has_footprint is None:
        has_footprint = any(x.startswith("plant.footprint") for x in sets)
    return spec, sets + (extra if has_footprint else [])


def run_once(binary, args):
    """(wall s, CPU s, user s, system s, minor faults) of one run of BINARY or BINARY@LIBDIR (module docstring)."""
    path, _, libdir = binary.partition("@")
    saved = os.environ.get("LD_LIBRARY_PATH")
    if libdir:
        os.environ["LD_LIBRARY_PATH"] = libdir
    try:
        wall, user, system, faults = measured([os.path.realpath(path)] + args)
        return wall, user + system, user, system, faults
    finally:
        if libdir:
            if saved is None:
                del os.environ["LD_LIBRARY_PATH"]
            else:
                os.environ["LD_LIBRARY_PATH"] = saved


def sweep_args(tmp, config, sets, samples):
    """`ntrailer sweep` arguments for `samples` runs of `config` with the --set overrides `sets`
    (a sweep file in tmp; its output directory emptied first: a sweep keeps the runs it finds)."""
    spec = os.path.join(tmp, "sweep.yaml")
    with open(spec, "w") as f:  # JSON strings are YAML strings
        f.write(f"base: {json.dumps(os.path.realpath(config))}\nname: cost\nsamples: {samples}\nset: {json.dumps(sets)}\n")
    out = os.path.join(tmp, "sweep-out")
    shutil.rmtree(out, ignore_errors=True)
    return ["sweep", spec, "--out", out, "--jobs", "1", "--quiet"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binaries", nargs="+")
    ap.add_argument("--runs", type=int, default=15)
    ap.add_argument("--case", type=int, action="append", help="only this run of runs() (repeatable)")
    ap.add_argument("--suite", action="store_true", help="the scenario suite's configs instead of runs()")
    ap.add_argument("--sweep", type=int, default=0, help="one `ntrailer sweep` of N runs per measurement")
    a = ap.parse_args()
    bins = a.binaries
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        cases = [c for k, c in enumerate(suite() if a.suite else runs(tmp)) if not a.case or k in a.case]
        times = {(c, b): [] for c in range(len(cases)) for b in bins}
        for _ in range(a.runs):
            for c, (_, config, sets) in enumerate(cases):
                for b in bins:
                    spec, own = footprint_sets(b, sets, True if a.suite else None)  # the suite's configs have their own
                    args = sweep_args(tmp, config, own, a.sweep) if a.sweep else ["run", config, "-o", out] + [x for s in own for x in ("--set", s)]
                    times[(c, b)].append(run_once(spec, args))
    for kind, k in (("CPU", 1), ("wall", 0), ("user", 2), ("system", 3), ("faults", 4)):
        for c, (label, _, _) in enumerate(cases):
            base = statistics.median(t[k] for t in times[(c, bins[0])])
            cells = []
            for b in bins:
                xs = [t[k] for t in times[(c, b)]]
                lo, hi = quartiles(xs)
                m = statistics.median(xs)
                scale, unit = (1, "") if kind == "faults" else (1e3, " ms")
                ratio = f"{100 * (m / base - 1):+.1f} %" if base else "n/a"  # a system time of 0 ticks
                cells.append(f"{m * scale:.1f}{unit} ({lo * scale:.1f}-{hi * scale:.1f}) {ratio}")
            print(f"{kind}, {label}: " + " | ".join(cells))
    print("binaries: " + " | ".join(bins))


if __name__ == "__main__":
    main()
