#!/usr/bin/env python3
"""Footprints, swept path and off-tracking of a run of the scenario suite (docs/scenarios.md).

The bodies are rectangles around each segment's axle midpoint, in the segment's frame (x forward):
from -rear to +front along the axis and +-width/2 across. Two vehicles (configs/scenarios/*.yaml):
the paper's robot (L_i = 0.25 m) and the full-size road train (L_i = 5 m). The chain is rebuilt
from the last trailer's posture and the joint angles with tools/plot.py's segment_postures
(theta_{i-1} = theta_i + beta_i, axle_{i-1} = axle_i + L_i (cos theta_i, sin theta_i)).

Usage: scenario_swept.py RUN_DIR   prints the metrics as JSON (off_tracking_max, swept_area,
       swept_radius_max/min about the origin, cross_track_max/rms, completed_fraction).
"""

import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot  # noqa: E402  (Run, segment_postures)

# (front, rear, width) of the tractor and of each trailer [m], per vehicle (by its L_1).
# Full size: a 2.55 m wide road vehicle (the EU maximum width, Directive 96/53/EC); the tractor's
# front is 5.2 m ahead of its rear axle (3.8 m wheelbase + 1.4 m front overhang), trailers reach
# from 4.5 m ahead of their axle (0.5 m behind the hitch) to 2.0 m behind it.
FOOTPRINTS = {
    5.0: {"tractor": (5.2, 1.0, 2.55), "trailer": (4.5, 2.0, 2.55)},
    0.25: {"tractor": (0.20, 0.05, 0.15), "trailer": (0.20, 0.05, 0.15)},
}


def footprint_of(lengths):
    """The (front, rear, width) table of the vehicle with these lengths."""
    key = min(FOOTPRINTS, key=lambda k: abs(k - lengths[0]))
    if abs(key - lengths[0]) > 1e-9:
        raise plot.PlotError(f"no footprint for L_1 = {lengths[0]} (known: {sorted(FOOTPRINTS)})")
    return FOOTPRINTS[key]


def rectangles(postures, table):
    """Corner arrays (4 x 2) of every body at one instant, tractor first."""
    footprint = [table["tractor" if i == 0 else "trailer"] for i in range(len(postures[0]))]
    return [np.array(c) for c in plot.footprint_corners(postures, footprint)]


def chain(run, k, lengths):
    return plot.vehicle_at(run, k, lengths, [0.0] * run.n)


def edge_points(corners, per_edge=20):
    """Points along the edges of a rectangle (its nearest and farthest points lie on them)."""
    s = np.linspace(0.0, 1.0, per_edge, endpoint=False)[:, None]
    return np.vstack([corners[j] + s * (corners[(j + 1) % 4] - corners[j]) for j in range(4)])


def polyline_distance(points, polyline):
    """Distance of each point to a polyline (segments between consecutive vertices)."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a
    dd = np.maximum((d * d).sum(axis=1), 1e-300)
    out = np.empty(len(points))
    for j, p in enumerate(points):
        u = np.clip(((p - a) * d).sum(axis=1) / dd, 0.0, 1.0)
        out[j] = np.sqrt((((a + u[:, None] * d) - p) ** 2).sum(axis=1)).min()
    return out


def stride_of(run, samples=400):
    return max(1, len(run.t) // samples)


def off_tracking_max(run, lengths):
    """max over logged samples of the last trailer's distance to the tractor's traced path, where
    the trailer is abreast of it (its nearest point is not an end of the traced polyline)."""
    ks = range(0, len(run.t), stride_of(run))
    tractor = np.array([chain(run, k, lengths)[1][0] for k in ks])
    trailer = np.array([chain(run, k, lengths)[1][-1] for k in ks])
    best = 0.0
    for j in range(2, len(trailer)):
        poly = tractor[: j + 1]
        d_all = np.sqrt(((poly - trailer[j]) ** 2).sum(axis=1))
        nearest = int(d_all.argmin())
        if 0 < nearest < j:
            best = max(best, float(polyline_distance(trailer[j : j + 1], poly)[0]))
    return best


def swept(run, lengths, cell=None):
    """Swept area (grid of cell^2 cells covered by any body at any logged sample) and the
    largest/smallest distance of a body point from the origin."""
    table = footprint_of(lengths)
    from matplotlib.path import Path
    rects = [r for k in range(0, len(run.t), stride_of(run)) for r in rectangles(chain(run, k, lengths), table)]
    allc = np.vstack(rects)
    cell = cell or lengths[0] / 25.0
    lo, hi = allc.min(axis=0) - cell, allc.max(axis=0) + cell
    gx, gy = np.meshgrid(np.arange(lo[0], hi[0], cell) + cell / 2, np.arange(lo[1], hi[1], cell) + cell / 2)
    grid = np.column_stack([gx.ravel(), gy.ravel()])
    covered = np.zeros(len(grid), dtype=bool)
    for r in rects:
        near = np.flatnonzero(((grid >= r.min(axis=0)) & (grid <= r.max(axis=0))).all(axis=1))
        covered[near[Path(r).contains_points(grid[near])]] = True
    radii = np.concatenate([np.hypot(*edge_points(r).T) for r in rects])
    return {"swept_area": float(covered.sum() * cell * cell), "swept_radius_max": float(radii.max()),
            "swept_radius_min": float(radii.min()), "rectangles": rects}


def metrics(run_dir):
    run = plot.Run(run_dir, need_config=True)
    lengths, _ = run.plant_geometry()
    ex, ey, th = (np.array(run.col(c)) for c in ("e_x", "e_y", "theta_t"))
    d = np.sin(th) * ex - np.cos(th) * ey  # offset along the reference's left normal
    sw = swept(run, lengths)
    sw.pop("rectangles")
    return dict(sw, off_tracking_max=off_tracking_max(run, lengths),
                cross_track_max=float(np.abs(d).max()), cross_track_rms=float(np.sqrt((d * d).mean())),
                max_abs_beta=float(max(np.abs(run.col(f"beta_{i}")).max() for i in range(1, run.n + 1))))


if __name__ == "__main__":
    print(json.dumps(metrics(sys.argv[1]), indent=1))
