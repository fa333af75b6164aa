#!/usr/bin/env python3
"""How a change of the swept path moves the summaries (docs/scenarios.md, "How the swept region is
built"; docs/performance.md, "Scenario metrics"): runs every configs/scenarios/*.yaml, Sim1 with the
robot's footprint and the 45-s circle with a footprint (tests/bench/metrics_cost.py's runs) with two
`ntrailer` binaries (BINARY or BINARY@LIBDIR, as in metrics_cost.py) and compares their summary.json
field by field: swept_area and swept_width_max are printed as a Markdown table (before, after,
relative change); every other field but the timing ones must be bit-identical (exit 1 and the differing fields if not).

usage: tests/bench/swept_change.py BEFORE_BINARY AFTER_BINARY
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from metrics_cost import ROOT, runs  # noqa: E402

SWEPT = ("swept_area", "swept_width_max")
TIMING = ("wall_s", "controller_step_median_s", "controller_step_max_s", "run_wall_s")  # golden.py's


def cases(tmp):
    """(label, config, --set overrides) of the compared runs: the scenarios, then the benches' runs
    that have a footprint."""
    out = [(os.path.basename(c)[:-5], c, []) for c in sorted(glob.glob(os.path.join(ROOT, "configs", "scenarios", "*.yaml")))]
    return out + [r for r in runs(tmp) if any(s.startswith("plant.footprint") for s in r[2])]


def summary(binary, config, sets, out):
    """summary.json of one run of BINARY (or BINARY@LIBDIR) on CONFIG into folder OUT."""
    path, _, libdir = binary.partition("@")
    env = dict(os.environ, **({"LD_LIBRARY_PATH": libdir} if libdir else {}))
    args = [os.path.realpath(path), "run", config, "-o", out] + [a for s in sets for a in ("--set", s)]
    subprocess.run(args, check=True, env=env, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def differing(a, b, prefix=""):
    """The keys (dotted paths) whose values differ between the two JSON values, swept fields aside."""
    if isinstance(a, dict) and isinstance(b, dict):
        keys = sorted(set(a) | set(b))
        return [d for k in keys if k not in SWEPT + TIMING for d in differing(a.get(k), b.get(k), prefix + k + ".")]
    return [] if a == b and type(a) is type(b) else [prefix.rstrip(".")]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = sys.argv[1:]
    bad = False
    print("| run | swept_area before → after [m²] | change | swept_width_max before → after [m] | change |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for label, config, sets in cases(tmp):
            a = summary(before, config, sets, os.path.join(tmp, "a"))
            b = summary(after, config, sets, os.path.join(tmp, "b"))
            row = [label]
            for k in SWEPT:
                x, y = a.get(k), b.get(k)
                change = "–" if x is None or y is None else ("0" if x == y else f"{(y - x) / x:+.2e}")
                row += [f"{x!r} → {y!r}", change]
            print("| " + " | ".join(row) + " |")
            for d in differing(a, b):
                bad = True
                print(f"  {label}: {d} differs: {a.get(d, '?')!r} vs {b.get(d, '?')!r}", file=sys.stderr)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
