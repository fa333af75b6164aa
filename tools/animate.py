#!/usr/bin/env python3
"""Animate a run: the vehicle (segments, axles, joints, the last trailer and the tractor) moving
along its trace, with the reference vehicle and the reference path, as MP4 or GIF.

A run directory is what `ntrailer run CONFIG --out DIR` (or ntrailer.run(..., out=DIR)) writes:
DIR/timeseries.csv (β_i, θ_N, x_N, y_N, the reference) and DIR/config.yaml (the lengths L_i and
hitch offsets b_i). The drawing is tools/plot.py's (Fig. 4), frame by frame.

Usage:
  python3 tools/animate.py RUN_DIR -o out.mp4|out.gif [--fps 20] [--speed 3] [--start 0] [--end T]
                                   [--dpi 90] [--no-reference]
    --speed   simulated seconds per second of video (default 3: Sim1's 60 s in a 20 s video)
    MP4 needs ffmpeg (Debian: ffmpeg), GIF needs Pillow (Debian: python3-pil).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot  # noqa: E402  (tools/plot.py: the run reader and the vehicle drawing)


def frame_indices(run, fps, speed, start, end):
    """Indices of the logged samples shown, one per frame, from `start` to `end` seconds."""
    t = run.t
    end = t[-1] if end is None else min(end, t[-1])
    step = speed / fps
    if step <= 0 or end < start:
        raise plot.PlotError("--fps and --speed must be > 0 and --end >= --start")
    indices, time = [], start
    while time <= end + 1e-9:
        k = run.index_at(time)
        if not indices or k != indices[-1]:
            indices.append(k)
        time += step
    return indices


def make_animation(plt, run, indices, fps, show_reference=True):
    """The matplotlib FuncAnimation of the vehicle at the given samples."""
    from matplotlib.animation import FuncAnimation
    lengths, offsets = run.plant_geometry()
    footprint = run.footprint()  # plant.footprint, or None
    scale = sum(lengths) / len(lengths)
    fig, ax = plt.subplots(figsize=(7.0, 5.6))
    if show_reference:
        ax.plot(run.col("x_t"), run.col("y_t"), color="green", lw=0.8, ls="--", label="reference path")
    trace, = ax.plot([], [], color="tab:blue", lw=1.2, label="last-trailer trace")
    margin = 1.5 * sum(lengths)
    xs = run.col("x_N") + (run.col("x_t") if show_reference else [])
    ys = run.col("y_N") + (run.col("y_t") if show_reference else [])
    ax.set_xlim(min(xs) - margin, max(xs) + margin)
    ax.set_ylim(min(ys) - margin, max(ys) + margin)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=7, loc="upper right")
    clock = ax.text(0.02, 0.96, "", transform=ax.transAxes, fontsize=9, va="top")
    drawn = []

    def draw(frame):
        for artist in drawn:
            artist.remove()
        before_lines, before_patches = len(ax.lines), len(ax.patches)
        k = indices[frame]
        if show_reference:
            plot.draw_vehicle(ax, plot.vehicle_at(run, k, lengths, offsets, reference=True), scale,
                              color="green", lw=0.8, zorder=4, trailer_color="green", tractor_color="green",
                              alpha=0.6)
        vehicle = plot.vehicle_at(run, k, lengths, offsets)
        if footprint:
            plot.draw_footprints(ax, vehicle, footprint, color="tab:orange", zorder=4.5)
        plot.draw_vehicle(ax, vehicle, scale, color="0.2", lw=1.1, zorder=5)
        drawn[:] = list(ax.lines[before_lines:]) + list(ax.patches[before_patches:])
        trace.set_data(run.col("x_N")[:k + 1], run.col("y_N")[:k + 1])
        e = run.cols.get("e_norm")
        clock.set_text(f"t = {run.t[k]:6.2f} s" + (f"   |e| = {e[k]:.2e}" if e else ""))
        return drawn + [trace, clock]

    ax.set_title(run.title(), fontsize=10)
    fig.tight_layout()
    return fig, FuncAnimation(fig, draw, frames=len(indices), interval=1000.0 / fps, blit=False)


def writer_for(path, fps):
    from matplotlib import animation
    ext = os.path.splitext(path)[1].lower()
    if ext == ".gif":
        return animation.PillowWriter(fps=fps)
    if ext in (".mp4", ".m4v", ".mkv"):
        if not animation.FFMpegWriter.isAvailable():
            raise plot.PlotError("MP4 needs ffmpeg (Debian: ffmpeg); write a .gif instead")
        return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise plot.PlotError(f"-o {path}: expected a .mp4 or .gif file")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("Usage:", 1)[1])
    p.add_argument("run")
    p.add_argument("-o", "--out", required=True, help="out.mp4 or out.gif")
    p.add_argument("--fps", type=float, default=20.0)
    p.add_argument("--speed", type=float, default=3.0, help="simulated seconds per video second")
    p.add_argument("--start", type=float, default=0.0)
    p.add_argument("--end", type=float)
    p.add_argument("--dpi", type=float, default=90.0)
    p.add_argument("--no-reference", action="store_true", help="draw neither the reference path nor vehicle")
    args = p.parse_args(argv)
    try:
        plt = plot.import_matplotlib()
        run = plot.Run(args.run, need_config=True)
        indices = frame_indices(run, args.fps, args.speed, args.start, args.end)
        writer = writer_for(args.out, args.fps)
        fig, animation = make_animation(plt, run, indices, args.fps, not args.no_reference)
        animation.save(args.out, writer=writer, dpi=args.dpi)
        plt.close(fig)
    except plot.PlotError as err:
        print(f"animate.py: error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {args.out} ({len(indices)} frames)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
