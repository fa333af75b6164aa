#!/usr/bin/env python3
"""Draw the paper's figures (Figs. 4-7) from ntrailer run outputs, as PNG and SVG.

A run directory is what `ntrailer run CONFIG --out DIR` writes: DIR/timeseries.csv (required),
DIR/config.yaml (required for fig4: lengths and hitch offsets) and DIR/summary.json (optional).

Usage:
  python3 tools/plot.py fig4 RUN_DIR [--out PREFIX] [--times 0,3,6,...]
      x-y plane (Fig. 4): last-trailer path, reference path with green posture marks, the
      vehicle at several instants (t = 0 in magenta), the reference vehicle q_t(0) in green.
  python3 tools/plot.py fig5 RUN_DIR [--out PREFIX] [--full-range]
      Fig. 5: |e_theta|, |e_x|, |e_y| (log); beta_i with beta_ti dashed; omega_0 and v_0.
  python3 tools/plot.py fig6 RUN_DIR_A RUN_DIR_B [...] [--labels A B ...] [--out PREFIX]
      Fig. 6: ||e_bar(t)|| of several runs overlaid (log). Default prefix: RUN_DIR_A/fig6.
  python3 tools/plot.py fig7 RUN_DIR [--out PREFIX]
      Fig. 7: posture errors (log) and joint angles.
  python3 tools/plot.py all RUN_DIR [--out PREFIX]
      fig4 and fig5 of one run (PREFIX-fig4, PREFIX-fig5 if --out is given).

Common options: --formats png,svg (default both), --dpi 110.
Default output prefix: RUN_DIR/fig4 (writes RUN_DIR/fig4.png and RUN_DIR/fig4.svg), etc.

Needs matplotlib (Debian: python3-matplotlib); PyYAML is used when present, otherwise a minimal
reader for ntrailer's own config.yaml. If the `python3` found first cannot import matplotlib,
the script re-runs itself once with /usr/bin/python3 when that one can.
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

SYSTEM_PYTHON = "/usr/bin/python3"


class PlotError(Exception):
    """An error reported to the user as one line, without a traceback."""


# ----------------------------------------------------------------------------------------------
# Environment
# ----------------------------------------------------------------------------------------------

def import_matplotlib():
    """Import matplotlib with the Agg backend; re-exec with the system Python if it is missing."""
    try:
        import matplotlib
    except ImportError:
        if (os.environ.get("NTRAILER_PLOT_REEXEC") != "1" and os.path.exists(SYSTEM_PYTHON)
                and os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON)):
            probe = subprocess.run([SYSTEM_PYTHON, "-c", "import matplotlib"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if probe.returncode == 0:
                env = dict(os.environ, NTRAILER_PLOT_REEXEC="1")
                sys.stdout.flush()
                os.execve(SYSTEM_PYTHON, [SYSTEM_PYTHON] + sys.argv, env)
        raise PlotError(f"matplotlib is not importable by {sys.executable} "
                        "(install Debian's python3-matplotlib and run with /usr/bin/python3)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


plt = None  # set in main()


# ----------------------------------------------------------------------------------------------
# Reading a run
# ----------------------------------------------------------------------------------------------

def require_file(path):
    if not os.path.isfile(path):
        raise PlotError(f"missing file: {path}")
    return path


def read_timeseries(path):
    """Return {column name: list of floats} from a CSV with a header row."""
    with open(require_file(path), newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            raise PlotError(f"empty file: {path}")
        header = [h.strip() for h in header]
        cols = {h: [] for h in header}
        for lineno, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise PlotError(f"{path}:{lineno}: {len(row)} fields, header has {len(header)}")
            try:
                for h, v in zip(header, row):
                    cols[h].append(float(v))
            except ValueError:
                raise PlotError(f"{path}:{lineno}: not a number in column {h!r}: {v!r}")
    if not cols.get("t"):
        raise PlotError(f"{path}: no data rows (or no column 't')")
    return cols


def parse_scalar(text):
    """A YAML scalar or flow list of scalars, as the minimal reader understands it."""
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        inner = text[1:-1].strip()
        return [parse_scalar(x) for x in inner.split(",")] if inner else []
    if text.startswith("{") and text.endswith("}"):
        pairs = [x.split(":", 1) for x in text[1:-1].split(",") if ":" in x]
        return {k.strip(): parse_scalar(v) for k, v in pairs}
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'":
        return text[1:-1]
    try:
        return float(text) if re.search(r"[.eE]|inf|nan", text) else int(text)
    except ValueError:
        return text


def read_yaml_minimal(text):
    """Block mappings with scalar or flow-list values (enough for ntrailer's config.yaml).

    List items ("- ...") and flow mappings are kept as raw strings or skipped; only the plant,
    name and horizon keys are needed here."""
    root = {}
    stack = [(-1, root)]
    for raw in text.splitlines():
        line = re.sub(r"\s+#.*$", "", raw).rstrip()
        if not line.strip() or line.lstrip().startswith(("#", "-")):
            continue
        indent = len(line) - len(line.lstrip())
        m = re.match(r"\s*([^:]+):\s*(.*)$", line)
        if not m:
            continue
        key, value = m.group(1).strip(), m.group(2)
        while stack[-1][0] >= indent:
            stack.pop()
        parent = stack[-1][1]
        if value == "":
            parent[key] = {}
            stack.append((indent, parent[key]))
        else:
            parent[key] = parse_scalar(value)
    return root


def read_config(path):
    with open(require_file(path)) as f:
        text = f.read()
    try:
        import yaml
    except ImportError:
        return read_yaml_minimal(text)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise PlotError(f"{path}: not valid YAML: {err}")
    return data if isinstance(data, dict) else {}


def as_floats(values, what, path):
    try:
        return [float(v) for v in values]
    except (TypeError, ValueError):
        raise PlotError(f"{path}: {what} is not a list of numbers: {values!r}")


class Run:
    """One run directory: time series, resolved config (if any) and summary (if any)."""

    def __init__(self, path, need_config=False):
        if not os.path.isdir(path):
            raise PlotError(f"run directory not found: {path}")
        self.path = path
        self.csv_path = os.path.join(path, "timeseries.csv")
        self.cols = read_timeseries(self.csv_path)
        self.n = self._count_trailers()
        cfg_path = os.path.join(path, "config.yaml")
        if need_config or os.path.isfile(cfg_path):
            self.config = read_config(cfg_path)
        else:
            self.config = {}
        self.cfg_path = cfg_path
        self.summary = self._read_summary()
        self.name = str(self.config.get("name") or os.path.basename(os.path.normpath(path)))

    def _count_trailers(self):
        n = 0
        while f"beta_{n + 1}" in self.cols:
            n += 1
        if n == 0:
            raise PlotError(f"{self.csv_path}: no beta_1 column")
        return n

    def _read_summary(self):
        p = os.path.join(self.path, "summary.json")
        if not os.path.isfile(p):
            return {}
        try:
            with open(p) as f:
                return json.load(f)
        except (OSError, ValueError):
            return {}

    def col(self, name):
        if name not in self.cols:
            raise PlotError(f"{self.csv_path}: missing column {name!r}")
        return self.cols[name]

    @property
    def t(self):
        return self.cols["t"]

    def plant_geometry(self):
        """(lengths L_1..L_N, hitch offsets b_1..b_N) of the simulated plant."""
        plant = self.config.get("plant")
        if not isinstance(plant, dict) or "lengths" not in plant:
            raise PlotError(f"{self.cfg_path}: no plant.lengths")
        lengths = as_floats(plant["lengths"], "plant.lengths", self.cfg_path)
        offsets = [0.0] * self.n
        if plant.get("model", "standard") == "off_axle" or "hitch_offsets" in plant:
            offsets = as_floats(plant.get("hitch_offsets", []), "plant.hitch_offsets",
                                self.cfg_path)
        if len(lengths) != self.n or len(offsets) != self.n:
            raise PlotError(f"{self.cfg_path}: plant.lengths/hitch_offsets do not have "
                            f"{self.n} entries (the number of beta columns)")
        return lengths, offsets

    def footprint(self):
        """plant.footprint as one (front, rear, width) per segment, tractor first; None without it."""
        plant = self.config.get("plant")
        given = plant.get("footprint") if isinstance(plant, dict) else None
        if given is None:
            return None
        if not isinstance(given, dict):
            raise PlotError(f"{self.cfg_path}: plant.footprint is not a map")
        lists = [as_floats(given.get(k, []), f"plant.footprint.{k}", self.cfg_path)
                 for k in ("front", "rear", "width")]
        if any(len(v) != self.n + 1 for v in lists):
            raise PlotError(f"{self.cfg_path}: plant.footprint.front/rear/width do not have "
                            f"{self.n + 1} entries (tractor and {self.n} trailers)")
        return list(zip(*lists))

    def index_at(self, time):
        """Index of the logged sample nearest to `time`."""
        t = self.t
        lo, hi = 0, len(t) - 1
        while lo < hi:
            mid = (lo + hi) // 2
            if t[mid] < time:
                lo = mid + 1
            else:
                hi = mid
        if lo > 0 and abs(t[lo - 1] - time) <= abs(t[lo] - time):
            lo -= 1
        return lo

    def title(self):
        status = self.summary.get("status")
        extra = f"  [status: {status}]" if status and status != "ok" else ""
        return self.name + extra


# ----------------------------------------------------------------------------------------------
# Geometry
# ----------------------------------------------------------------------------------------------

def segment_postures(betas, theta_n, x_n, y_n, lengths, offsets):
    """Postures of all segments from the last trailer's, ordered tractor (0) first.

    Returns (thetas, axles, joints): thetas[i], axles[i] = (x, y) of segment i = 0..N, and
    joints[i-1] = position of joint i (i = 1..N), a distance b_i behind axle i-1."""
    n = len(betas)
    thetas = [0.0] * (n + 1)
    axles = [(0.0, 0.0)] * (n + 1)
    joints = [(0.0, 0.0)] * n
    thetas[n], axles[n] = theta_n, (x_n, y_n)
    for i in range(n, 0, -1):
        th_i, (ax, ay) = thetas[i], axles[i]
        th_prev = th_i + betas[i - 1]
        jx, jy = ax + lengths[i - 1] * math.cos(th_i), ay + lengths[i - 1] * math.sin(th_i)
        b = offsets[i - 1]
        thetas[i - 1] = th_prev
        joints[i - 1] = (jx, jy)
        axles[i - 1] = (jx + b * math.cos(th_prev), jy + b * math.sin(th_prev))
    return thetas, axles, joints


def rotated(points, theta, origin):
    """Points given in a body frame (x forward), rotated by theta and moved to origin."""
    c, s = math.cos(theta), math.sin(theta)
    ox, oy = origin
    return [(ox + c * px - s * py, oy + s * px + c * py) for px, py in points]


def draw_vehicle(ax, postures, scale, color, lw, zorder, trailer_color="red",
                 tractor_color="black", alpha=1.0):
    """Draw segments, wheel axles, joints, the last trailer (rectangle) and tractor (triangle)."""
    from matplotlib.patches import Polygon
    thetas, axles, joints = postures
    n = len(joints)
    half_axle = 0.28 * scale
    for i in range(1, n + 1):  # drawbar of trailer i: axle_i -> joint_i -> axle_{i-1}
        xs = [axles[i][0], joints[i - 1][0], axles[i - 1][0]]
        ys = [axles[i][1], joints[i - 1][1], axles[i - 1][1]]
        ax.plot(xs, ys, color=color, lw=lw, zorder=zorder, alpha=alpha, solid_capstyle="round")
    for i in range(n + 1):  # wheel axles
        bar = rotated([(0.0, -half_axle), (0.0, half_axle)], thetas[i], axles[i])
        ax.plot([p[0] for p in bar], [p[1] for p in bar], color=color, lw=2.2 * lw,
                zorder=zorder, alpha=alpha, solid_capstyle="butt")
    ax.plot([j[0] for j in joints], [j[1] for j in joints], "o", color=color,
            ms=2.5 + 1.5 * lw, zorder=zorder + 0.2, alpha=alpha)
    box = rotated([(-0.15 * scale, -0.2 * scale), (0.55 * scale, -0.2 * scale),
                   (0.55 * scale, 0.2 * scale), (-0.15 * scale, 0.2 * scale)],
                  thetas[n], axles[n])
    ax.add_patch(Polygon(box, closed=True, fill=False, ec=trailer_color, lw=1.4 * lw,
                         zorder=zorder + 0.1, alpha=alpha))
    tri = rotated([(0.5 * scale, 0.0), (-0.05 * scale, -0.2 * scale), (-0.05 * scale, 0.2 * scale)],
                  thetas[0], axles[0])
    ax.add_patch(Polygon(tri, closed=True, fc=tractor_color, ec=tractor_color, lw=0.8,
                         zorder=zorder + 0.1, alpha=alpha))


def footprint_corners(postures, footprint):
    """The outline (4 corners) of every segment's body: from −rear to +front along its axis around
    the axle midpoint, ±width/2 across (plant.footprint; docs/scenarios.md)."""
    thetas, axles, _ = postures
    return [rotated([(front, -width / 2), (front, width / 2), (-rear, width / 2), (-rear, -width / 2)],
                    theta, axle)
            for (front, rear, width), theta, axle in zip(footprint, thetas, axles)]


def draw_footprints(ax, postures, footprint, color, zorder, alpha=0.25):
    """The bodies of plant.footprint, filled, beneath the segment lines."""
    from matplotlib.patches import Polygon
    for corners in footprint_corners(postures, footprint):
        ax.add_patch(Polygon(corners, closed=True, fc=color, ec=color, lw=0.6, alpha=alpha, zorder=zorder))


def vehicle_at(run, k, lengths, offsets, reference=False):
    """Segment postures of the vehicle (or of the reference vehicle) at sample k."""
    if reference:
        betas = [run.col(f"beta_t_{i}")[k] for i in range(1, run.n + 1)]
        names = ("theta_t", "x_t", "y_t")
    else:
        betas = [run.col(f"beta_{i}")[k] for i in range(1, run.n + 1)]
        names = ("theta_N", "x_N", "y_N")
    th, x, y = (run.col(c)[k] for c in names)
    return segment_postures(betas, th, x, y, lengths, offsets if not reference else [0.0] * run.n)


# ----------------------------------------------------------------------------------------------
# Figures
# ----------------------------------------------------------------------------------------------

def default_times(t_end):
    """t = 0 and six more instants, denser in the transient."""
    fractions = (0.025, 0.05, 0.1, 0.2, 0.35, 0.6)
    return [0.0] + [round(f * t_end, 2) for f in fractions]


def mark_reference(ax, run, period):
    """Green posture marks (triangles along theta_t) every `period` seconds."""
    t, th, x, y = run.t, run.col("theta_t"), run.col("x_t"), run.col("y_t")
    next_mark = t[0]
    for k in range(len(t)):
        if t[k] + 1e-9 >= next_mark:
            ax.plot(x[k], y[k], marker=(3, 0, math.degrees(th[k]) - 90.0), ms=5,
                    color="green", mfc="none", mew=0.9, ls="none", zorder=2)
            next_mark += period


def fig4(run, times=None, mark_period=1.0):
    lengths, offsets = run.plant_geometry()
    footprint = run.footprint()  # plant.footprint: the bodies drawn beneath the segments
    scale = sum(lengths) / len(lengths)  # drawing scale ~ one segment length
    fig, ax = plt.subplots(figsize=(8.6, 6.0))
    ax.plot(run.col("x_t"), run.col("y_t"), color="green", lw=0.8, ls="--", zorder=1,
            label="reference path $(x_{tN}, y_{tN})$")
    mark_reference(ax, run, mark_period)
    ax.plot(run.col("x_N"), run.col("y_N"), color="tab:blue", lw=1.2, zorder=3,
            label="last-trailer path $(x_N, y_N)$")
    times = default_times(run.t[-1]) if times is None else times
    for time in times:
        k = run.index_at(time)
        first = k == 0
        vehicle = vehicle_at(run, k, lengths, offsets)
        if footprint:
            draw_footprints(ax, vehicle, footprint, color="magenta" if first else "tab:orange",
                            zorder=3.5)
        draw_vehicle(ax, vehicle, scale,
                     color="magenta" if first else "0.35", lw=1.3 if first else 0.9,
                     zorder=6 if first else 4)
        ax_n = (run.col("x_N")[k], run.col("y_N")[k])
        ax.annotate(f"{run.t[k]:g} s", ax_n, xytext=(4, -10), textcoords="offset points",
                    fontsize=7, color="magenta" if first else "0.3", zorder=7)
    draw_vehicle(ax, vehicle_at(run, 0, lengths, offsets, reference=True), scale,
                 color="green", lw=0.9, zorder=5, trailer_color="green", tractor_color="green")
    ax.plot([], [], marker=(3, 0, 0), ms=5, color="green", mfc="none", ls="none",
            label=f"reference posture every {mark_period:g} s")
    ax.plot([], [], color="magenta", lw=1.3, label="vehicle $q(0)$")
    ax.plot([], [], color="green", lw=0.9, label="reference vehicle $q_t(0)$")
    ax.plot([], [], color="0.35", lw=0.9, label="vehicle at later instants")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    ax.set_title(f"{run.title()}: (x, y) plane", fontsize=10)
    fig.tight_layout()
    return fig


def positive(values):
    """|values| with zeros as NaN, for log axes."""
    return [abs(v) if v != 0.0 else float("nan") for v in values]


def plot_posture_errors(ax, run):
    for name, label, color in (("e_theta", r"$|e_\theta|$ [rad]", "tab:blue"),
                               ("e_x", r"$|e_x|$ [m]", "tab:orange"),
                               ("e_y", r"$|e_y|$ [m]", "tab:green")):
        ax.semilogy(run.t, positive(run.col(name)), lw=0.9, color=color, label=label)
    ax.set_xlabel("t [s]")
    ax.set_title("last-trailer posture errors", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="major", lw=0.3, alpha=0.6)


def plot_joint_angles(ax, run):
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i in range(1, run.n + 1):
        c = colors[(i - 1) % len(colors)]
        ax.plot(run.t, run.col(f"beta_{i}"), lw=1.0, color=c, label=fr"$\beta_{i}$")
        ax.plot(run.t, run.col(f"beta_t_{i}"), lw=0.9, ls="--", color=c,
                label=fr"$\beta_{{t{i}}}$")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[rad]")
    ax.set_title(r"joint angles ($\beta_{ti}$ dashed)", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(True, lw=0.3, alpha=0.6)


def robust_range(values, lo_q=0.005, hi_q=0.995):
    s = sorted(values)
    lo, hi = s[int(lo_q * (len(s) - 1))], s[int(hi_q * (len(s) - 1))]
    pad = 0.15 * max(hi - lo, 1e-3)
    return lo - pad, hi + pad


def plot_inputs(ax, run, full_range=False):
    t, w, v = run.t, run.col("omega_0"), run.col("v_0")
    ax.plot(t, w, lw=0.9, color="tab:purple", label=r"$\omega_0$ [rad/s]")
    ax.plot(t, v, lw=0.9, color="tab:brown", label=r"$v_0$ [m/s]")
    ax.set_xlabel("t [s]")
    ax.set_title("tractor inputs", fontsize=9)
    ax.grid(True, lw=0.3, alpha=0.6)
    if not full_range:
        lo, hi = robust_range(w + v)
        if min(w + v) < lo or max(w + v) > hi:
            ax.set_ylim(lo, hi)
            kw = max(range(len(w)), key=lambda k: abs(w[k]))
            kv = max(range(len(v)), key=lambda k: abs(v[k]))
            ax.text(0.98, 0.04, f"axis clipped; peaks: $\\omega_0$ = {w[kw]:.3g} rad/s "
                    f"(t = {t[kw]:g} s),\n$v_0$ = {v[kv]:.3g} m/s (t = {t[kv]:g} s)",
                    transform=ax.transAxes, ha="right", va="bottom", fontsize=6.5,
                    bbox=dict(fc="white", ec="0.7", alpha=0.85))
    ax.legend(fontsize=7, loc="upper right")


def fig5(run, full_range=False):
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 3.8))
    plot_posture_errors(axes[0], run)
    plot_joint_angles(axes[1], run)
    plot_inputs(axes[2], run, full_range)
    fig.suptitle(run.title(), fontsize=10)
    fig.tight_layout()
    return fig


# Line styles of overlaid runs; their period (6) differs from tab10's (10), so runs i and j share
# colour and style only if they are 30 apart, and beyond 10 runs the colours are distinct anyway.
LINE_STYLES = ["-", "--", "-.", ":", (0, (5, 1.5, 1, 1.5, 1, 1.5)), (0, (8, 2))]


def run_styles(n):
    """A distinct (colour, line style) per run: tab10 colours for up to 10 runs, else n colours
    sampled from the turbo colour map; line styles cycling through LINE_STYLES."""
    if n <= 10:
        colours = [plt.get_cmap("tab10")(i) for i in range(n)]
    else:
        colours = [plt.get_cmap("turbo")(0.05 + 0.9 * i / (n - 1)) for i in range(n)]
    return [(colours[i], LINE_STYLES[i % len(LINE_STYLES)]) for i in range(n)]


def fig6(runs, labels=None):
    if labels and len(labels) != len(runs):
        raise PlotError(f"--labels has {len(labels)} entries for {len(runs)} runs")
    columns = min(3, len(runs))
    rows = -(-len(runs) // columns)
    fig, ax = plt.subplots(figsize=(7.0, 4.2 + 0.22 * rows))
    for run, (colour, style), label in zip(runs, run_styles(len(runs)), labels or [r.title() for r in runs]):
        ax.semilogy(run.t, positive(run.col("e_norm")), lw=1.2, color=colour, ls=style, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\|\bar e(\tau)\|$")
    ax.set_title("last-trailer posture error norm", fontsize=10)
    ax.grid(True, which="major", lw=0.3, alpha=0.6)
    # Below the axes (and the x label), never over the curves; savefig's tight box includes it.
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=columns, frameon=False,
              handlelength=3.5)
    fig.tight_layout()
    return fig


def run_notes(config):
    """Hitch offsets and measurement-noise variances of a run, as short texts (may be empty)."""
    def section(name):
        value = config.get(name)
        return value if isinstance(value, dict) else {}

    notes = []
    offsets = section("plant").get("hitch_offsets")
    if offsets:
        notes.append(f"hitch offsets {offsets} m")
    variance = section("noise").get("variance")
    if isinstance(variance, dict):
        nonzero = {}
        for k, v in variance.items():
            try:
                if float(v) != 0.0:
                    nonzero[k] = float(v)
            except (TypeError, ValueError):
                pass
        if nonzero:
            notes.append("noise variances " + ", ".join(f"{k} {v:g}" for k, v in nonzero.items()))
    return notes


def fig7(run):
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 3.8))
    plot_posture_errors(axes[0], run)
    plot_joint_angles(axes[1], run)
    notes = run_notes(run.config)
    fig.suptitle(run.title() + (" — " + "; ".join(notes) if notes else ""), fontsize=9)
    fig.tight_layout()
    return fig


# ----------------------------------------------------------------------------------------------
# Output and command line
# ----------------------------------------------------------------------------------------------

def save(fig, prefix, formats, dpi):
    folder = os.path.dirname(os.path.abspath(prefix))
    try:
        os.makedirs(folder, exist_ok=True)
        for ext in formats:
            path = f"{prefix}.{ext}"
            fig.savefig(path, dpi=dpi, bbox_inches="tight")
            print(f"wrote {path}")
    except OSError as err:
        raise PlotError(f"cannot write {prefix}.*: {err}")
    finally:
        plt.close(fig)


def parse_times(text):
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise PlotError(f"--times: expected comma-separated seconds, got {text!r}")


def build_parser():
    p = argparse.ArgumentParser(description="Draw the paper's figures from ntrailer runs.",
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("Usage:", 1)[1])
    sub = p.add_subparsers(dest="command", required=True)

    def common(sp):
        sp.add_argument("--out", metavar="PREFIX", help="output path without extension")
        sp.add_argument("--formats", default="png,svg", help="comma-separated (default png,svg)")
        sp.add_argument("--dpi", type=float, default=110.0)

    for name in ("fig4", "fig5", "fig7", "all"):
        sp = sub.add_parser(name)
        sp.add_argument("run")
        common(sp)
        if name in ("fig4", "all"):
            sp.add_argument("--times", help="instants to draw the vehicle at, e.g. 0,3,6,12")
            sp.add_argument("--mark-period", type=float, default=1.0,
                            help="seconds between green reference marks (default 1)")
        if name in ("fig5", "all"):
            sp.add_argument("--full-range", action="store_true",
                            help="do not clip the input axis to the bulk of the data")
    sp = sub.add_parser("fig6")
    sp.add_argument("runs", nargs="+")
    sp.add_argument("--labels", nargs="+")
    common(sp)
    return p


def run_command(args):
    formats = [f.strip().lower() for f in args.formats.split(",") if f.strip()]
    unknown = [f for f in formats if f not in ("png", "svg", "pdf")]
    if unknown or not formats:
        raise PlotError(f"--formats: expected png, svg and/or pdf, got {args.formats!r}")
    out = lambda run_dir, name, suffix="": args.out + suffix if args.out else os.path.join(
        run_dir, name)
    if args.command == "fig6":
        runs = [Run(d) for d in args.runs]
        save(fig6(runs, args.labels), out(args.runs[0], "fig6"), formats, args.dpi)
        return
    need_config = args.command in ("fig4", "all")
    run = Run(args.run, need_config=need_config)
    times = parse_times(args.times) if getattr(args, "times", None) else None
    if args.command in ("fig4", "all"):
        suffix = "-fig4" if args.command == "all" else ""
        save(fig4(run, times, args.mark_period), out(args.run, "fig4", suffix), formats,
             args.dpi)
    if args.command in ("fig5", "all"):
        suffix = "-fig5" if args.command == "all" else ""
        save(fig5(run, args.full_range), out(args.run, "fig5", suffix), formats, args.dpi)
    if args.command == "fig7":
        save(fig7(run), out(args.run, "fig7"), formats, args.dpi)


def main(argv=None):
    global plt
    args = build_parser().parse_args(argv)
    try:
        plt = import_matplotlib()
        run_command(args)
    except PlotError as err:
        print(f"plot.py: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
