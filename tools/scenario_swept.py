#!/usr/bin/env python3
"""The geometry of a run of the scenario suite (docs/scenarios.md): its swept-path metrics and the
footprints to draw.

The metrics are the run's own (summary.json, computed in C++ from plant.footprint: off_tracking_max,
cross_track_max/rms, swept_area, swept_width_max); this adds only what the suite's EU turning-circle
check needs beyond them: the largest and smallest distance of a body point from the origin (the
ring's centre). The footprints are the run's config.yaml plant.footprint; the chain is rebuilt from
the last trailer's posture and the joint angles with tools/plot.py's segment_postures
(theta_{i-1} = theta_i + beta_i, axle_{i-1} = axle_i + L_i (cos theta_i, sin theta_i)).

Usage: scenario_swept.py RUN_DIR   prints the metrics as JSON (off_tracking_max, cross_track_max/rms,
       swept_area, swept_width_max, swept_radius_max/min about the origin, max_abs_beta).
"""

import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot  # noqa: E402  (Run, segment_postures, footprint_corners)

SUMMARY_FIELDS = ("off_tracking_max", "cross_track_max", "cross_track_rms", "swept_area", "swept_width_max",
                  "max_abs_beta")


def footprint_of(run):
    """plant.footprint of the run's config.yaml: (front, rear, width) per segment, tractor first."""
    table = run.footprint()
    if table is None:
        raise plot.PlotError(f"{run.cfg_path}: no plant.footprint (the scenario configs carry one)")
    return table


def chain(run, k, lengths):
    return plot.vehicle_at(run, k, lengths, [0.0] * run.n)


def stride_of(run, samples=400):
    return max(1, len(run.t) // samples)


def rectangles(run, lengths, ks):
    """Corner arrays (4 x 2) of every body at the logged samples ks, tractor first at each."""
    table = footprint_of(run)
    return [np.array(c) for k in ks for c in plot.footprint_corners(chain(run, k, lengths), table)]


def edge_points(corners, per_edge=20):
    """Points along the edges of a rectangle (its nearest and farthest points lie on them)."""
    s = np.linspace(0.0, 1.0, per_edge, endpoint=False)[:, None]
    return np.vstack([corners[j] + s * (corners[(j + 1) % 4] - corners[j]) for j in range(4)])


def swept_radii(run, lengths):
    """The largest and smallest distance from the origin of a body point, over every logged sample."""
    radii = np.concatenate([np.hypot(*edge_points(r).T) for r in rectangles(run, lengths, range(len(run.t)))])
    return {"swept_radius_max": float(radii.max()), "swept_radius_min": float(radii.min())}


def metrics(run_dir):
    run = plot.Run(run_dir, need_config=True)
    lengths, _ = run.plant_geometry()
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    return dict(swept_radii(run, lengths), **{k: summary[k] for k in SUMMARY_FIELDS})


if __name__ == "__main__":
    print(json.dumps(metrics(sys.argv[1]), indent=1))
