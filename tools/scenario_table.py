#!/usr/bin/env python3
"""The tables of docs/scenarios.md ("Scenario suite") from a compare run of the suite.

  ntrailer compare --spec configs/studies/scenarios.yaml --out DIR
  for d in DIR/runs/*__vfo; do /usr/bin/python3 tools/scenario_swept.py $d > $d/swept.json; done
  python3 tools/scenario_table.py DIR

Table 1 (every tracker): summary.json fields. Table 2 (VFO): tools/scenario_swept.py's metrics (summary.json's
swept-path fields and the swept radii about the origin).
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


def main(folder):
    runs = os.path.join(folder, "runs")
    print("| scenario | tracker | termination | t_end [s] | ‖ē‖ tail max [m] | max \\|β\\| [rad] | "
          "ω_0 peak [rad/s] | v_0 peak [m/s] | jack-knife margin [rad] |")
    print("|---|---|---|---|---|---|---|---|---|")
    geometry = []
    for d in sorted(os.listdir(runs)):
        name, tracker = d.split("__")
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


if __name__ == "__main__":
    main(sys.argv[1])
