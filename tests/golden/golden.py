#!/usr/bin/env python3
"""Bit-identical results across refactors (issue 9).

  golden.py record NTRAILER OUT.json   run every run config of configs/ and a small sweep, store
                                       the numbers (summary fields, per-column digests of the time
                                       series, the sweep's runs.csv rows)
  golden.py check  NTRAILER GOLDEN.json  rerun and compare; exit 1 on any difference

Numbers are compared as IEEE-754 bit patterns, not as text: a change of the number format (e.g.
%.17g -> shortest round trip) keeps every number, a change of any bit does not. Columns or summary
fields that a later version adds are allowed; every recorded one must still be there and equal.
Timing fields (wall_s, controller_step_*) are not results and are skipped.
"""
import csv
import hashlib
import json
import os
import struct
import subprocess
import sys
import tempfile

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TIMING = ("wall_s", "controller_step_median_s", "controller_step_max_s", "run_wall_s")
SWEEP = """base: {src}/configs/paper/sim2.yaml
name: golden
seed: 42
samples: 3
grid: {{controller.gains.2: [4, 6]}}
random:
  plant.initial.x: {{uniform: [-0.2, 0.2]}}
  plant.initial.theta: {{normal: [3.14159, 0.1]}}
set: [horizon=1.5]
"""


# Variants of the paper's runs through other code paths (every tracker; the jet-based exact
# beta_dot, saturated and filtered; Levant; second-order filter; the adaptive integrator).
VARIANTS = [(cfg, label, sets) for cfg in ("configs/paper/sim1.yaml", "configs/paper/sim2.yaml") for label, sets in [
    ("kanayama", ["controller.tracker={plugin: kanayama}"]),
    ("samson", ["controller.tracker={plugin: samson}"]),
    ("morin_samson", ["controller.tracker={plugin: morin_samson}"]),
    ("dfl", ["controller.tracker={plugin: dfl}"]),
    ("tangent", ["controller.tracker={plugin: tangent}"]),
    ("analytic-sat0.5", ["controller.estimators={plugin: analytic, params: {limit: 0.5}}"]),
    ("analytic-lp0.02", ["controller.estimators={plugin: analytic, params: {T_F: 0.02}}"]),
    ("analytic-kanayama", ["controller.estimators={plugin: analytic, params: {limit: 0.5}}",
                           "controller.tracker={plugin: kanayama}", "horizon=10"]),
    ("levant-n2", ["controller.estimators={plugin: levant, params: {order: 2, L: 1, discretisation: homogeneous}}"]),
    ("filtered2", ["controller.estimators={plugin: filtered, params: {T_F: 0.02, order: 2}}"]),
    ("dopri5", ["simulation.integrator=dopri5", "horizon=10"]),
]]


# Analysis commands whose printed numbers must stay the same.
COMMANDS = [["stability", "{src}/configs/paper/sim2.yaml"], ["stability", "{src}/configs/paper/sim1.yaml"],
            ["design", "{src}/configs/scale/n10.yaml", "--q", "100"]]


def run_configs():
    """Every config under configs/ that is a single run (not a sweep or compare spec)."""
    out = []
    for root, _, files in os.walk(os.path.join(SRC, "configs")):
        for f in sorted(files):
            if not f.endswith(".yaml"):
                continue
            path = os.path.join(root, f)
            with open(path) as fh:
                text = fh.read()
            if "\nbase:" in "\n" + text or "\nscenarios:" in "\n" + text:
                continue
            out.append(os.path.relpath(path, SRC))
    return sorted(out)


def bits(x):
    return struct.pack("<d", float(x))


def digest_column(values):
    h = hashlib.sha256()
    for v in values:
        h.update(bits(v) if v != "" else b"<empty>")
    return h.hexdigest()[:32]


def flatten(prefix, value, into):
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(f"{prefix}.{k}" if prefix else k, v, into)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(f"{prefix}.{i}", v, into)
    else:
        into[prefix] = value


def summary_numbers(path):
    with open(path) as fh:
        s = json.load(fh)
    flat = {}
    flatten("", s, flat)
    out = {}
    for k, v in flat.items():
        if k.split(".")[0] in TIMING:
            continue
        if isinstance(v, bool) or v is None or isinstance(v, str):
            out[k] = v
        else:
            out[k] = bits(v).hex()
    return out


def timeseries_digests(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    cols = {name: digest_column([r[j] for r in body]) for j, name in enumerate(header)}
    return {"rows": len(body), "columns": cols}


def sweep_rows(path):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for r in rows:
        rec = {}
        for k, v in r.items():
            if k in TIMING:
                continue
            try:
                rec[k] = bits(v).hex()
            except ValueError:
                rec[k] = v
        out.append(rec)
    return out


def record(binary, only=None):
    """Runs everything (record) or only the runs a golden file holds (check: `only` = its run keys)."""
    result = {"runs": {}, "sweep": None, "commands": {}}
    for args in COMMANDS:
        p = subprocess.run([binary] + [a.format(src=SRC) for a in args], check=True, capture_output=True, text=True)
        result["commands"][" ".join(args)] = p.stdout
    with tempfile.TemporaryDirectory() as tmp:
        for cfg in run_configs():
            if only is not None and cfg not in only:
                continue
            out = os.path.join(tmp, cfg.replace("/", "_"))
            subprocess.run([binary, "run", os.path.join(SRC, cfg), "--out", out], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            result["runs"][cfg] = {"summary": summary_numbers(os.path.join(out, "summary.json")),
                                   "timeseries": timeseries_digests(os.path.join(out, "timeseries.csv"))}
        for cfg, label, sets in VARIANTS:
            if only is not None and cfg + ":" + label not in only:
                continue
            out = os.path.join(tmp, cfg.replace("/", "_") + "-" + label)
            args = [binary, "run", os.path.join(SRC, cfg), "--out", out]
            for s in sets:
                args += ["--set", s]
            subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            result["runs"][cfg + ":" + label] = {
                "summary": summary_numbers(os.path.join(out, "summary.json")),
                "timeseries": timeseries_digests(os.path.join(out, "timeseries.csv"))}
        spec = os.path.join(tmp, "sweep.yaml")
        with open(spec, "w") as fh:
            fh.write(SWEEP.format(src=SRC))
        subprocess.run([binary, "sweep", spec, "--out", os.path.join(tmp, "sweep"), "--jobs", "2", "--quiet"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        result["sweep"] = sweep_rows(os.path.join(tmp, "sweep", "runs.csv"))
    return result


def compare(golden, now):
    diffs = []
    for cfg, g in golden["runs"].items():
        n = now["runs"].get(cfg)
        if n is None:
            diffs.append(f"{cfg}: not run")
            continue
        for k, v in g["summary"].items():
            if n["summary"].get(k, "<missing>") != v:
                diffs.append(f"{cfg}: summary.{k}: {v} -> {n['summary'].get(k, '<missing>')}")
        gt, nt = g["timeseries"], n["timeseries"]
        if gt["rows"] != nt["rows"]:
            diffs.append(f"{cfg}: timeseries rows {gt['rows']} -> {nt['rows']}")
        for c, d in gt["columns"].items():
            if nt["columns"].get(c) != d:
                diffs.append(f"{cfg}: timeseries column {c} differs")
    for c, text in golden.get("commands", {}).items():
        if now["commands"].get(c) != text:
            diffs.append(f"'ntrailer {c}' prints something else:\n{now['commands'].get(c)}")
    gs, ns = golden["sweep"], now["sweep"]
    if len(gs) != len(ns):
        diffs.append(f"sweep: {len(gs)} rows -> {len(ns)}")
    for i, (a, b) in enumerate(zip(gs, ns)):
        for k, v in a.items():
            if b.get(k, "<missing>") != v:
                diffs.append(f"sweep row {i}: {k}: {v} -> {b.get(k, '<missing>')}")
    return diffs


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("record", "check"):
        print(__doc__)
        return 2
    mode, binary, file = sys.argv[1:]
    golden = None
    if mode == "check":
        with open(file) as fh:
            golden = json.load(fh)
    now = record(binary, None if golden is None else set(golden["runs"]))
    if mode == "record":
        with open(file, "w") as fh:
            json.dump(now, fh, indent=1, sort_keys=True)
        print(f"recorded {len(now['runs'])} runs and {len(now['sweep'])} sweep rows into {file}")
        return 0
    diffs = compare(golden, now)
    for d in diffs:
        print("DIFF", d)
    print(f"{len(golden['runs'])} runs, {len(golden['sweep'])} sweep rows: "
          + ("identical" if not diffs else f"{len(diffs)} differences"))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
