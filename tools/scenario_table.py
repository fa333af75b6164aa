#!/usr/bin/env python3
"""The tables of docs/scenarios.md ("Scenario suite") from a compare run of the suite.

  ntrailer compare --spec configs/studies/scenarios.yaml --out DIR
  for d in DIR/runs/*__vfo; do /usr/bin/python3 tools/scenario_swept.py $d > $d/swept.json; done
  python3 tools/scenario_table.py DIR

Table 1 (every tracker): summary.json fields. Table 2 (VFO): tools/scenario_swept.py's metrics (summary.json's
swept-path fields and the swept radii about the origin).
Table 3 (the runs labelled SCENARIO-limits, with plant.actuator): a cell per tracker.
The row formats are those tests/docs/check_numbers.py fills from fresh runs.
"""

import json
import os
import sys

JACKKNIFE_LIMIT = 2.8  # simulation.jackknife_limit (default)
ROW = ("| {name} | {tracker} | {termination} | {t_end:.4g} | {e_norm_tail_max} | {max_abs_beta:.3g} | "
       "{max_abs_omega0:.3g} | {max_abs_v0:.3g} | {margin:.3g} |")
GEOMETRY = ("| {name} | {off_tracking_max:.3g} | {cross_track_max:.3g} | {cross_track_rms:.3g} | "
            "{swept_area:.3g} | {swept_width_max:.3g} | {swept_radius_max:.3g} | {swept_radius_min:.3g} |")


def row(name, tracker, s):
    tail = s["e_norm_tail_max"]
    return ROW.format(name=name, tracker=tracker, termination=s["termination"], t_end=s["t_end"],
                      e_norm_tail_max="–" if tail is None else f"{tail:.3g}", max_abs_beta=s["max_abs_beta"],
                      margin=JACKKNIFE_LIMIT - s["max_abs_beta"], max_abs_omega0=s["max_abs_omega0"],
                      max_abs_v0=s["max_abs_v0"])


TRACKERS = ("vfo", "kanayama", "samson", "morin_samson", "dfl", "tangent")


def limits_cell(s):
    """ok, tail ‖ē‖ max, saturated_fraction (and 'not completed'); or the early termination."""
    if s["termination"] != "ok":
        return f"**{s['termination']}**, sat {s['saturated_fraction']:.2f}"
    tail = s["e_norm_tail_max"]
    cell = f"ok, tail {'–' if tail is None else format(tail, '.3g')}, sat {s['saturated_fraction']:.2f}"
    return cell if s["completed"] else cell + ", not completed"


def limits_table(runs, order):
    print("| scenario (limits on) | " + " | ".join(TRACKERS) + " |")
    print("|---" * (len(TRACKERS) + 1) + "|")
    for name in order:
        cells = []
        for tracker in TRACKERS:
            with open(os.path.join(runs, f"{name}-limits__{tracker}", "summary.json")) as f:
                cells.append(limits_cell(json.load(f)))
        print(f"| {name} | " + " | ".join(cells) + " |")


def main(folder):
    runs = os.path.join(folder, "runs")
    print("| scenario | tracker | termination | t_end [s] | ‖ē‖ tail max [m] | max \\|β\\| [rad] | "
          "ω_0 peak [rad/s] | v_0 peak [m/s] | jack-knife margin [rad] |")
    print("|---|---|---|---|---|---|---|---|---|")
    geometry = []
    limited = []
    for d in sorted(os.listdir(runs)):
        name, tracker = d.split("__")
        if name.endswith("-limits"):
            if tracker == TRACKERS[0]:
                limited.append(name[: -len("-limits")])
            continue
        with open(os.path.join(runs, d, "summary.json")) as f:
            print(row(name, tracker, json.load(f)))
        swept = os.path.join(runs, d, "swept.json")
        if tracker == "vfo" and os.path.isfile(swept) and os.path.getsize(swept):
            with open(swept) as f:
                geometry.append(GEOMETRY.format(name=name, **json.load(f)))
    print()
    print("| scenario (VFO) | off_tracking_max [m] | cross_track_max [m] | cross_track_rms [m] | "
          "swept_area [m²] | swept_width_max [m] | swept radius max [m] | swept radius min [m] |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(geometry))
    if limited:
        print()
        limits_table(runs, limited)


if __name__ == "__main__":
    main(sys.argv[1])
