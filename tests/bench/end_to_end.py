#!/usr/bin/env python3
"""Whole-process benchmark: `ntrailer run configs/paper/sim1.yaml` (default logging: the full
timeseries.csv every 10 ms, config.yaml, summary.json) against the bare loop `sim1_bare` (the same
equations hand-inlined, no output; tests/bench/sim1_bare.cpp), run alternately, one process at a time.

For each command: the median wall time and CPU time (user + system of the child, from wait4) over
--runs runs; the ratio of the medians, and the spread of the per-pair ratios (quartiles), which the
machine's drift moves least. Before timing, the bare loop's outcome is checked against the
framework's summary.json (final and tail-max ‖ē‖ within 1e-6 relative).

usage: tests/bench/end_to_end.py [--runs 31] [--bare build/bin/sim1_bare] [--breakdown] [NTRAILER ...]
Several NTRAILER binaries (e.g. a build of main and one of a branch) are interleaved too, each
against the same bare runs. --breakdown adds, per binary, the same run with one logged row per
60 s (`simulation.log_period=60`: start-up and loop, no output; log_period is also the scenario
metrics' off-tracking decimation, so that work drops out with the rows) and a 10-ms run (start-up only), and
the bare loop's own start-up (`sim1_bare 0`: a 0-s horizon), so that the gap splits into start-up,
simulation loop and output. --sync adds, per binary, the run with the rows written in the simulation's
thread (`output.writer_thread=false`; binaries without that key fail), so that the writer thread's
wall and CPU are interleaved with the synchronous output's. --threads R splits each binary's CPU
time by thread with `perf record -e task-clock` (R runs each, one sample per 0.1 ms of a thread's
CPU): the simulation thread's CPU is the run's critical path, the wall time it would take with a
second core free, which a loaded machine's wall time does not show. docs/performance.md, "End to end".
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(ROOT, "configs", "paper", "sim1.yaml")


def timed(argv):
    """Runs argv (stdout, stderr discarded): (wall s, CPU s of the child)."""
    wall, user, system, _ = measured(argv)
    return wall, user + system


def measured(argv):
    """Runs argv (stdout, stderr discarded): (wall s, user s, system s, minor page faults) of the
    child, from wait4."""
    with open(os.devnull, "wb") as null:
        t0 = time.perf_counter()
        pid = os.posix_spawn(argv[0], argv, os.environ, file_actions=[
            (os.POSIX_SPAWN_DUP2, null.fileno(), 1), (os.POSIX_SPAWN_DUP2, null.fileno(), 2)])
        _, status, usage = os.wait4(pid, 0)
        wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"end_to_end: {' '.join(argv)} failed ({status})")
    return wall, usage.ru_utime, usage.ru_stime, usage.ru_minflt


def check(bare, ntrailer, out):
    """The bare loop must reproduce the framework's run."""
    subprocess.run([ntrailer, "run", CONFIG, "-o", out], check=True, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    fields = subprocess.run([bare], check=True, capture_output=True, text=True).stdout.split()
    for name, value in (("e_norm_final", float(fields[1])), ("e_norm_tail_max", float(fields[2]))):
        rel = abs(value - s[name]) / abs(s[name])
        if rel > 1e-6:
            sys.exit(f"end_to_end: the bare loop's {name} {value} differs from {ntrailer}'s {s[name]} by {rel:.2e}")


def thread_split(argv, runs, tmp):
    """Median CPU ms of the process's first thread (the simulation) and of all others, from
    perf's task-clock samples per thread (one per 0.1 ms)."""
    data = os.path.join(tmp, "perf.data")
    main_ms, other_ms = [], []
    for _ in range(runs):
        subprocess.run(["perf", "record", "-q", "-e", "task-clock", "-c", "100000", "-o", data, "--"] + argv,
                       check=True, capture_output=True)
        tids = subprocess.run(["perf", "script", "-i", data, "-F", "pid,tid"], check=True, capture_output=True,
                              text=True).stdout.split("\n")
        counts = {}
        for line in tids:
            f = line.split("/") if "/" in line else line.split()
            if len(f) == 2:
                counts[(f[0].strip(), f[1].strip())] = counts.get((f[0].strip(), f[1].strip()), 0) + 1
        main = sum(n for (pid, tid), n in counts.items() if pid == tid)
        main_ms.append(main * 0.1)
        other_ms.append((sum(counts.values()) - main) * 0.1)
    return statistics.median(main_ms), statistics.median(other_ms)


def quartiles(xs):
    if len(xs) < 2:
        return xs[0], xs[0]
    q = statistics.quantiles(xs, n=4)
    return q[0], q[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ntrailer", nargs="*", default=[os.path.join(ROOT, "build", "bin", "ntrailer")])
    ap.add_argument("--bare", default=os.path.join(ROOT, "build", "bin", "sim1_bare"))
    ap.add_argument("--runs", type=int, default=31)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--breakdown", action="store_true")
    ap.add_argument("--sync", action="store_true")
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    bins = [os.path.realpath(b) for b in a.ntrailer]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        for b in bins:
            check(a.bare, b, out)
        commands = [[a.bare]] + [[b, "run", CONFIG, "-o", out] for b in bins]
        labels = ["bare loop"] + bins
        if a.sync:
            for b in bins:
                commands.append([b, "run", CONFIG, "-o", out, "--set", "output.writer_thread=false"])
                labels.append(b + ", rows in the simulation's thread (output.writer_thread=false)")
        if a.breakdown:
            commands.append([a.bare, "0"])
            labels.append("bare loop, start-up only (0-s horizon)")
            for b in bins:
                commands.append([b, "run", CONFIG, "-o", out, "--set", "simulation.log_period=60"])
                labels.append(b + ", no output (log_period=60)")
                commands.append([b, "run", CONFIG, "-o", out, "--set", "horizon=0.01"])
                labels.append(b + ", start-up only (horizon=0.01)")
        if a.threads:
            split = [thread_split(c, a.threads, tmp) for c in commands]
        for _ in range(a.warmup):
            for c in commands:
                timed(c)
        times = [[] for _ in commands]
        for _ in range(a.runs):  # interleaved: bare, ntrailer 1, ntrailer 2, ...
            for c, t in zip(commands, times):
                t.append(timed(c))
    bare_wall = [w for w, _ in times[0]]
    bare_cpu = [c for _, c in times[0]]
    print(f"Sim1 end to end, {a.runs} interleaved runs each (load average {os.getloadavg()[0]:.2f}, nproc {os.cpu_count()})")
    for label, t in zip(labels, times):
        wall = [w for w, _ in t]
        cpu = [c for _, c in t]
        print(f"  {label}\n      wall {statistics.median(wall) * 1e3:7.1f} ms   cpu {statistics.median(cpu) * 1e3:7.1f} ms")
        if a.threads:
            main_ms, other_ms = split[labels.index(label)]
            print(f"      cpu by thread (perf, median of {a.threads}): simulation thread {main_ms:7.1f} ms "
                  f"({main_ms / split[0][0]:.3f} x the bare loop's), others {other_ms:7.1f} ms")
        if t is times[0]:
            continue
        pair_wall = [x / y for x, y in zip(wall, bare_wall)]
        pair_cpu = [x / y for x, y in zip(cpu, bare_cpu)]
        print("      / bare loop: ratio of medians wall %.3f, cpu %.3f;  per-pair ratio quartiles wall %.3f-%.3f, cpu %.3f-%.3f"
              % (statistics.median(wall) / statistics.median(bare_wall), statistics.median(cpu) / statistics.median(bare_cpu),
                 *quartiles(pair_wall), *quartiles(pair_cpu)))

if __name__ == "__main__":
    main()
