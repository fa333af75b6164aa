#!/usr/bin/env python3
"""The timeline of one sweep: where its wall time goes, and which part of it is serial.

Runs `ntrailer sweep` with NTRAILER_BATCH_TIMELINE set (app/batch/timeline.hpp: the batch process
and its workers mark their events on the shared monotonic clock) and splits the wall time, from the
spawn of the process to its reaping, into phases (milliseconds, medians over --runs repetitions):

  start       spawn -> cmd_sweep entered (exec, dynamic linking, static initialisation)
  plan        reading the sweep file, planning the runs
  db before   the database opened (and created) before the workers start
  to fork     the rest until the first worker is forked (resume check, stored keys)
  worker up   each fork -> its worker's first run starts (median of the workers); with a build that
              marks "forked", "worker up: fork" is its part in the batch process (the fork call)
  first run   (with a build that marks "loaded") how much longer a worker's first run takes than its
              median run: loading (config read, plugins loaded, resume key) and the rest (simulation)
  runs        first run started -> last run answered (the parallel part)
  end         last answer -> the batch's last file written (commit, runs.csv, aggregate)
  exit        -> reaped (destructors, process exit)

and, inside `runs`: each worker's busy time (run -> ran), its waiting between a run it answered and
the next it started (the round trip through the batch process), and its idle time at the tail;
and the CPU time of the batch process and of each worker (and its system part, "cpu sys", with a
build that marks "sys us"); with a build that marks them, their
page faults and context switches (waits: voluntary, preempted: involuntary) and the batch
process's wake-ups (polls that returned).

usage: tests/bench/sweep_timeline.py [--runs 9] [--jobs 2] [--samples 200] [NTRAILER ...]  (several: interleaved;
each needs the marks, i.e. a build with app/batch/timeline.hpp)
docs/performance.md, "Sweep overhead".
"""
import argparse
import collections
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from end_to_end import ROOT  # noqa: E402
from sweep_overhead import write_spec  # noqa: E402


def one(binary, spec, out, jobs, timeline):
    """One sweep: its events [(t, pid, event, index)] with the spawn and reaping as pid 0."""
    if os.path.exists(timeline):
        os.remove(timeline)
    env = dict(os.environ, NTRAILER_BATCH_TIMELINE=timeline)
    argv = [binary, "sweep", spec, "--out", out, "--jobs", str(jobs), "--quiet"]
    with open(os.devnull, "wb") as null:
        t0 = time.clock_gettime(time.CLOCK_MONOTONIC)
        pid = os.posix_spawn(binary, argv, env, file_actions=[
            (os.POSIX_SPAWN_DUP2, null.fileno(), 1), (os.POSIX_SPAWN_DUP2, null.fileno(), 2)])
        _, status, _ = os.wait4(pid, 0)
        t1 = time.clock_gettime(time.CLOCK_MONOTONIC)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"sweep_timeline: {' '.join(argv)} failed ({status})")
    events = [(t0, 0, "spawn", -1)]
    with open(timeline) as f:
        for line in f:
            t, p, *event, index = line.split()
            events.append((float(t), int(p), " ".join(event), int(index)))
    events.append((t1, 0, "reaped", -1))
    return sorted(events)


def phases(events, batch_pid):
    """The phases of one sweep (ms)."""
    first = lambda name, pid=None: min(t for t, p, e, _ in events if e == name and (pid is None or p == pid))  # noqa: E731
    last = lambda name, pid=None: max(t for t, p, e, _ in events if e == name and (pid is None or p == pid))  # noqa: E731
    forks = [t for t, p, e, _ in events if e == "fork"]
    workers = sorted({p for t, p, e, _ in events if e == "worker"})
    ms = lambda a, b: 1000 * (b - a)  # noqa: E731
    out = collections.OrderedDict()
    out["start"] = ms(first("spawn"), first("sweep"))
    out["plan"] = ms(first("sweep"), first("planned"))
    opened = [t for t, p, e, _ in events if e == "db opened" and t < forks[0]]
    out["db before"] = ms(first("planned"), opened[0]) if opened else 0.0
    out["to fork"] = ms(opened[0] if opened else first("planned"), forks[0])
    ups = [ms(f, first("run", w)) for f, w in zip(forks, workers)]
    out["worker up"] = statistics.median(ups)
    forked = [t for t, p, e, _ in events if e == "forked" and p == batch_pid]  # builds since sweep10
    if forked:  # its parts: the fork in the batch process; the worker's start until its first run
        out["worker up: fork"] = statistics.median(ms(f, g) for f, g in zip(forks, forked))
    out["runs"] = ms(first("run"), last("answer"))
    done = max(t for t, p, e, _ in events if p == batch_pid and e in ("aggregated", "exported"))
    cpu = {p: v / 1000 for t, p, e, v in events if e == "cpu us"}
    out["end"] = ms(last("answer"), done)
    out["exit"] = ms(done, first("reaped"))
    wd = [t for t, p, e, _ in events if p == batch_pid and e == "workers done"]
    if wd:  # the end's parts: what follows the last answer, in the batch process
        after = [(t, e) for t, p, e, _ in events if p == batch_pid and t >= wd[0]]
        at = lambda name: next((t for t, e in after if e == name), None)  # noqa: E731
        marks = [("end: to workers done", last("answer"), wd[0]), ("end: commit", at("commit"), at("committed")),
                 ("end: export", at("export"), at("exported")), ("end: reap", at("exported"), at("workers reaped")),
                 ("end: aggregate", at("workers reaped") or at("exported"), at("aggregated"))]
        for name, a, b in marks:
            if a is not None and b is not None:
                out[name] = ms(a, b)
    out["total"] = ms(first("spawn"), first("reaped"))
    busy, wait, tail = [], [], []
    for w in workers:
        mine = [(t, e) for t, p, e, _ in events if p == w and e in ("run", "ran")]
        busy.append(sum(ms(a[0], b[0]) for a, b in zip(mine, mine[1:]) if a[1] == "run" and b[1] == "ran"))
        wait.append(sum(ms(a[0], b[0]) for a, b in zip(mine, mine[1:]) if a[1] == "ran" and b[1] == "run"))
        tail.append(ms(last("ran", w), last("answer")))
    out["busy per worker"] = statistics.mean(busy)
    first_load, first_rest = [], []  # builds since sweep8 mark "loaded" (config read, plugins loaded, key sent)
    for w in workers:
        mine = [(t, e) for t, p, e, _ in events if p == w and e in ("run", "loaded", "ran")]
        runs = [(mine[i][0], mine[i + 1][0], mine[i + 2][0]) for i in range(len(mine) - 2)
                if [e for _, e in mine[i:i + 3]] == ["run", "loaded", "ran"]]
        if len(runs) > 2:
            load = statistics.median(b - a for a, b, _ in runs[1:])
            rest = statistics.median(c - b for _, b, c in runs[1:])
            first_load.append(1000 * (runs[0][1] - runs[0][0] - load))
            first_rest.append(1000 * (runs[0][2] - runs[0][1] - rest))
    if first_load:
        out["first run: load +"] = statistics.mean(first_load)  # over a worker's median run
        out["first run: sim +"] = statistics.mean(first_rest)
    out["waiting per worker"] = statistics.mean(wait)
    out["idle at the tail"] = max(tail)
    out["cpu, batch process"] = cpu[batch_pid]
    out["cpu per worker"] = statistics.mean(cpu[w] for w in workers)
    sys_ms = {p: v / 1000 for t, p, e, v in events if e == "sys us"}  # builds since sweep10
    if sys_ms:
        out["cpu sys, batch process"] = sys_ms[batch_pid]
        out["cpu sys per worker"] = statistics.mean(sys_ms[w] for w in workers)
    for name, what in (("minflt", "page faults"), ("nvcsw", "waits"), ("nivcsw", "preempted")):
        counts = {p: v for t, p, e, v in events if e == name}  # builds since sweep5 (timeline_cpu)
        if counts:
            out[f"{what}, batch process"] = counts[batch_pid]
            out[f"{what} per worker"] = statistics.mean(counts[w] for w in workers)
    wakeups = [v for t, p, e, v in events if e == "wakeups"]
    if wakeups:
        out["batch wake-ups"] = wakeups[0]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ntrailer", nargs="*", default=[os.path.join(ROOT, "build", "bin", "ntrailer")])
    ap.add_argument("--runs", type=int, default=9)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--samples", type=int, default=200)
    a = ap.parse_args()
    binaries = [os.path.realpath(b) for b in a.ntrailer]
    tables = {b: collections.defaultdict(list) for b in binaries}
    with tempfile.TemporaryDirectory() as tmp:
        spec = write_spec(tmp, a.samples)
        for _ in range(a.runs):
            for binary in binaries:  # interleaved
                out = tempfile.mkdtemp(dir=tmp)
                events = one(binary, spec, os.path.join(out, "out"), a.jobs, os.path.join(tmp, "timeline.txt"))
                batch = next(p for t, p, e, _ in events if e == "sweep")
                for k, v in phases(events, batch).items():
                    tables[binary][k].append(v)
    print(f"sweep timeline: {a.samples} x 0.5 s Sim2, --jobs {a.jobs}, {a.runs} repetitions "
          f"(load average {os.getloadavg()[0]:.2f}), ms, median (min-max)")
    for binary, table in tables.items():
        print(f"  {binary}")
        for k, v in table.items():
            print(f"    {k:20s} {statistics.median(v):8.2f}   ({min(v):.2f}-{max(v):.2f})")


if __name__ == "__main__":
    main()
