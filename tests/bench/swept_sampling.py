#!/usr/bin/env python3
"""What the log period does to the swept path (docs/scenarios.md, "Accuracy", "The sampling"): the swept
path is built from the segments' postures at t_j = j·simulation.log_period, so a body that turns fast
between two samples sweeps ground their chords and hulls leave out (a point at distance ρ from the
turning centre: ρ(ωΔt)²/8). Runs every run of tests/bench/swept_change.py (the scenarios, Sim1 with the
robot's footprint, the 45-s circle with one) with one `ntrailer` binary at each log period and prints,
as a Markdown table, swept_area and swept_width_max relative to those at the finest period, and the
run's omega0_peak (the applied |ω_0|: the robot's unbounded runs turn at 100-170 rad/s).

usage: tests/bench/swept_sampling.py BINARY [--set KEY=VALUE ...] [--period 0.01 --period 0.001 ...]
"""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from swept_change import SWEPT, cases, summary  # noqa: E402


def main():
    ap = argparse.ArgumentParser(usage=__doc__)
    ap.add_argument("binary")
    ap.add_argument("--set", action="append", default=[], help="an override added to every run")
    ap.add_argument("--period", action="append", type=float, help="log periods [s], the finest last")
    args = ap.parse_args()
    periods = args.period or [0.01, 0.005, 0.002, 0.001]
    head = [f"{k} at {p * 1e3:g} ms" + ("" if p == periods[-1] else " (relative)") for k in SWEPT for p in periods]
    print("| run | omega0_peak [rad/s] | " + " | ".join(head) + " |")
    print("|---|---" + "|---" * len(head) + "|")
    with tempfile.TemporaryDirectory() as tmp:
        for label, config, sets in cases(tmp):
            runs = [summary(args.binary, config, sets + args.set + [f"simulation.log_period={p}"], os.path.join(tmp, "r"))
                    for p in periods]
            row = [label, f"{runs[-1]['omega0_peak']:.3g}"]
            for k in SWEPT:
                fine = runs[-1].get(k)
                for r in runs:
                    x = r.get(k)
                    row.append("–" if x is None or fine is None else (f"{x:.6g}" if r is runs[-1] else f"{(x - fine) / fine:+.2e}"))
            print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
