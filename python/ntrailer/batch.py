"""Many runs from Python: ntrailer.sweep and ntrailer.compare.

Both drive the CLI's batch machinery (`ntrailer sweep`, `ntrailer compare`) in a child process, so
they inherit its worker processes, crash isolation and resume, and return its table (runs.csv,
table.csv) as columns: a Table (dict of NumPy arrays), or a pandas DataFrame when pandas is
installed. Progress lines of the CLI are shown on sys.stderr (a notebook shows them too).
"""

import contextlib
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import warnings

import numpy as np

from . import _ntrailer
from .errors import InputError
from .runs import config_file, path_list, set_overrides


class Table(dict):
    """A table as {column name: 1-D NumPy array} (numbers as int64 or float64, empty cells NaN;
    text columns as arrays of str), all of one length. A sweep's table also has .points (see sweep)."""

    points = None

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(dict(self))


def _column(values):
    """The NumPy array of one CSV column: int64 if every cell is an integer, float64 if every
    non-empty cell is a number (empty: NaN), else str."""
    try:
        return np.array([int(v) for v in values], dtype=np.int64)
    except (ValueError, OverflowError):
        pass
    try:
        return np.array([int(v) for v in values], dtype=np.uint64)  # seeds use all 64 bits
    except (ValueError, OverflowError):
        pass
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def read_table(path, as_pandas=None):
    """A CSV file with a header as a Table (or a pandas DataFrame, see sweep)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    table = Table((name, _column([r[i] for r in rows])) for i, name in enumerate(header))
    return _maybe_pandas(table, as_pandas)


def _maybe_pandas(table, as_pandas):
    if as_pandas is False:
        return table
    try:
        import pandas  # noqa: F401
    except ImportError:
        if as_pandas:
            raise
        return table
    return table.to_pandas()


def cli():
    """The ntrailer executable: $NTRAILER_CLI, else the one built or installed with this module."""
    from . import _location as built
    for candidate in (os.environ.get("NTRAILER_CLI"), built.CLI, shutil.which("ntrailer")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    raise RuntimeError("the ntrailer executable was not found (set NTRAILER_CLI)")


NOT_SIMULATED = 3  # the batch commands' exit status when some run was not simulated (its row says why)


def _run_cli(args, progress):
    """Runs the CLI, forwarding its progress (stderr) as it comes; InputError on exit status 2; a
    warning when some run was not simulated (exit status 3: the table is complete all the same)."""
    proc = subprocess.Popen([cli()] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = bytearray()
    while True:
        chunk = proc.stderr.read1(4096)
        if not chunk:
            break
        err += chunk
        if progress:
            sys.stderr.write(chunk.decode(errors="replace"))
            sys.stderr.flush()
    code = proc.wait()
    text = err.decode(errors="replace")
    if code == 2:
        lines = [l for l in text.splitlines() if l.startswith("error: ")]
        raise InputError(lines[-1][len("error: "):] if lines else text.strip())
    if code == NOT_SIMULATED:
        lines = text.strip().splitlines()
        warnings.warn(f"ntrailer {args[0]}: {lines[-1] if lines else 'some runs were not simulated'}", stacklevel=3)
    elif code != 0:
        raise RuntimeError(f"ntrailer {args[0]} failed (exit status {code}): {text.strip()}")


@contextlib.contextmanager
def _folder(out):
    """`out` (created), or a temporary folder removed afterwards — by a background thread, since
    removing a thousand run folders can take longer than the sweep (the interpreter waits for it
    at exit)."""
    if out is not None:
        os.makedirs(out, exist_ok=True)
        yield os.fspath(out)
        return
    folder = tempfile.mkdtemp(prefix="ntrailer-batch-")
    try:
        yield folder
    finally:
        threading.Thread(target=shutil.rmtree, args=(folder, True), name="ntrailer-cleanup").start()


@contextlib.contextmanager
def _spec_file(spec):
    """A sweep file: the path given, or a dict written to a temporary file (its `base` relative
    to the current folder)."""
    if isinstance(spec, (str, os.PathLike)):
        yield os.fspath(spec)
        return
    spec = dict(spec)
    if "base" in spec:
        spec["base"] = os.path.abspath(os.fspath(spec["base"]))
    folder = tempfile.mkdtemp(prefix="ntrailer-sweep-")
    try:
        path = os.path.join(folder, f"{spec.get('name', 'sweep')}.yaml")
        with open(path, "w") as f:
            f.write(_ntrailer.yaml_text(spec, False) + "\n")
        yield path
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _common(jobs, plugin_path):
    args = [] if jobs is None else ["--jobs", str(int(jobs))]
    for p in path_list(plugin_path):
        args += ["--plugin-path", p]
    return args


def sweep(spec, jobs=None, out=None, plugin_path=None, progress=True, as_pandas=None, keep_runs=False):
    """Runs a sweep (docs/configuration.md, "Sweeps") and returns its runs.csv as a table.

    spec        a sweep file, or a dict with its keys: base (a config path, relative to the current
                folder), grid {key path: [values], or name: {"zip": {key path: [values], ...}}
                for keys varied together}, random, samples, seed, set [...], name, success
                {"below": threshold, "field": metric}
    jobs        parallel worker processes (default: all cores)
    out         the sweep's folder (runs.csv, results.db, aggregate.*, and runs/<id>/ with
                keep_runs); rerunning resumes it. None: a temporary folder, removed after reading
    keep_runs   keep each run's folder runs/<id>/ (config, time series, summary), as --keep-runs
    progress    show the CLI's progress on sys.stderr
    as_pandas   None: a pandas DataFrame if pandas is installed, else a Table; True/False: force
    Raises InputError for an invalid sweep or base config.

    With several runs per grid point (samples > 1) the per-grid-point statistics (points.csv: the
    point's columns, runs, ok, success, success_rate, METRIC_p05/_p50/_p95) come with the table:
    table.points (a Table) or, for a DataFrame, table.attrs["points"]; else None.
    """
    with _spec_file(spec) as path, _folder(out) as folder:
        keep = ["--keep-runs"] if keep_runs else []
        _run_cli(["sweep", path, "--out", folder] + keep + _common(jobs, plugin_path), progress)
        table = read_table(os.path.join(folder, "runs.csv"), as_pandas)
        points = os.path.join(folder, "points.csv")
        points = read_table(points, as_pandas) if os.path.exists(points) else None
        if isinstance(table, Table):
            table.points = points
        else:
            table.attrs["points"] = points
        return table


def _variant_text(label, overrides):
    return f"{label}: " + "; ".join(set_overrides(overrides))


def compare(configs, variants=None, set=None, jobs=None, out=None, plugin_path=None, progress=True,
            as_pandas=None):
    """Runs every config x every variant as `ntrailer compare` and returns table.csv as a table.

    configs   one config (path or dict) or a list of them
    variants  {label: overrides} (overrides as for run's `set`), or a list of
              "LABEL: KEY=VALUE; KEY=VALUE" strings; None: each config as it is
    set       overrides applied to every run
    jobs, out, plugin_path, progress, as_pandas: as for sweep (out also gets table.md, e_norm.png)
    """
    if isinstance(configs, (str, os.PathLike, dict)):
        configs = [configs]
    if isinstance(variants, dict):
        variants = [_variant_text(label, o) for label, o in variants.items()]
    args = []
    for v in variants or []:
        args += ["--variant", v]
    for s in set_overrides(set):
        args += ["--set", s]
    with contextlib.ExitStack() as stack, _folder(out) as folder:
        paths = [stack.enter_context(config_file(c))[0] for c in configs]
        _run_cli(["compare"] + paths + args + ["--out", folder] + _common(jobs, plugin_path), progress)
        return read_table(os.path.join(folder, "table.csv"), as_pandas)
