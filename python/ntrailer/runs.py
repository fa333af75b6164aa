"""One run from Python: ntrailer.run, ntrailer.validate, the Result, and ntrailer.plugins."""

import contextlib
import json
import os
import shutil
import tempfile
import warnings

from . import _ntrailer
from .errors import InputError

DICT_CONFIG = "<dict>"  # how error messages name a config given as a dict


def path_list(value):
    """None, one path or a list of paths -> list of str."""
    if value is None:
        return []
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    return [os.fspath(p) for p in value]


def set_overrides(set):
    """`set` as --set strings: a "KEY=VALUE" string, a list of them, or a dict {key path: value}
    whose values are written as YAML flow text (30 -> "30", [1, 2] -> "[1, 2]", "pi/2" -> "pi/2")."""
    if set is None:
        return []
    if isinstance(set, str):
        return [set]
    if isinstance(set, dict):
        return [f"{key}={_ntrailer.yaml_text(value, True)}" for key, value in set.items()]
    return [str(s) for s in set]


@contextlib.contextmanager
def config_file(config):
    """The path of `config` (a path, or a dict written to a temporary YAML file) and the text that
    stands for the temporary file in messages (None for a path)."""
    if isinstance(config, (str, os.PathLike)):
        yield os.fspath(config), None
        return
    if not isinstance(config, dict):
        raise TypeError(f"config must be a path or a dict, not {type(config).__name__}")
    config = dict(config)
    if "plugin_path" in config:  # relative to the current folder, as a path given to run() would be
        config["plugin_path"] = [os.path.abspath(p) for p in path_list(config["plugin_path"])]
    folder = tempfile.mkdtemp(prefix="ntrailer-config-")
    try:
        path = os.path.join(folder, "config.yaml")
        with open(path, "w") as f:
            f.write(_ntrailer.yaml_text(config, False) + "\n")
        yield path, path
    finally:
        shutil.rmtree(folder, ignore_errors=True)


@contextlib.contextmanager
def _input_errors_from(temporary):
    """Re-raises InputError with a temporary config file's name replaced by "<dict>"."""
    try:
        yield
    except InputError as e:
        if temporary is None or temporary not in e.text:
            raise
        raise InputError(e.text.replace(temporary, DICT_CONFIG)) from None


class Result:
    """What one run produced, in memory.

    summary      dict: the fields of summary.json (status, e_norm_final, beta_final, ...)
    timeseries   dict of 1-D NumPy float arrays, one per column of timeseries.csv (t, beta_1, ...,
                 e_norm, omega_0, v_0, beta_d_1, ...), one row per logged sample
    termination  dict: reason (ok, jack_knife, divergence, non_finite, plugin_error, time_limit),
                 status (the human-readable line), time, joint, plugin, value (None when not known)
    config_yaml  str: the fully resolved config (the text of config.yaml)
    config       dict: the same, parsed
    name         the run's name;  out  the folder written (None when kept in memory)
    """

    def __init__(self, raw, out):
        self.name = raw["name"]
        self.summary = json.loads(raw["summary_json"])
        self.timeseries = raw["columns"]
        self.termination = raw["termination"]
        self.config_yaml = raw["config_yaml"]
        self.out = out
        self._config = None

    @property
    def config(self):
        if self._config is None:
            self._config = _ntrailer.python_value(self.config_yaml)
        return self._config

    def __repr__(self):
        rows = len(self.timeseries.get("t", ()))
        return (f"<ntrailer.Result {self.name!r}: {self.termination['reason']}, "
                f"e_norm_final={self.summary.get('e_norm_final')}, {rows} samples>")


def run(config, set=None, out=None, plugin_path=None, tracker=None):
    """Simulates one config and returns its Result.

    config       a config file (path) or a dict with the same content (docs/configuration.md)
    set          overrides, as --set: "KEY.PATH=VALUE", a list of them, or {key path: value}
    out          a folder to write config.yaml, timeseries.csv and summary.json into, as
                 `ntrailer run --out`; None (default): nothing is written
    plugin_path  folders searched for plugins first (one path or a list), as --plugin-path
    tracker      an ntrailer.Tracker (e.g. a Python subclass) whose law replaces the config's
                 tracker plugin (the config still names a valid tracker)

    Raises InputError for invalid input (with .key_path, .file, .line); an exception raised by a
    Python tracker's law is re-raised after the run. The simulation releases the GIL: runs in
    several Python threads proceed in parallel (unless their tracker is written in Python).
    """
    sets = set_overrides(set)
    label = type(tracker).__qualname__ if tracker is not None else ""
    with config_file(config) as (path, temporary), _input_errors_from(temporary):
        raw = _ntrailer.run(path, sets, path_list(plugin_path), None if out is None else os.fspath(out), tracker, label)
    return Result(raw, None if out is None else os.fspath(out))


def validate(config, set=None, plugin_path=None):
    """Checks a config (and overrides) as `ntrailer validate` does; returns the resolved config as
    a dict. Raises InputError when it is invalid."""
    with config_file(config) as (path, temporary), _input_errors_from(temporary):
        text = _ntrailer.validate(path, set_overrides(set), path_list(plugin_path))
    return _ntrailer.python_value(text)


def plugins(plugin_path=None):
    """Every plugin found on the search path (plugin_path first, then NTRAILER_PLUGIN_PATH, then the
    built-in folder), as `ntrailer plugins` lists them: a list of dicts with kind ("tracker",
    "estimator", ...), interface ("ntrailer.tracker/2"), name, version, description, citation,
    file, capabilities (interfaces) and parameters (a list of dicts: name, type, default (YAML
    text or None), min, max, min_exclusive, max_exclusive, choices, description, unit, describe
    (the one-line spec)). A file on the search path that is not a usable plugin is reported by a
    warning (the CLI's "not loaded" list)."""
    found = _ntrailer.plugins(path_list(plugin_path))
    for bad in found["problems"]:
        warnings.warn(f"not loaded: {bad['file']}: {bad['reason']}", stacklevel=2)
    return found["plugins"]


def schema():
    """The config schema, as `ntrailer schema --json`: {"schema": "ntrailer run config", "keys":
    [...]}, one dict per key in the order of config.yaml with path ("simulation.substeps"), kind,
    type (e.g. "real > 0 [s]"), required, default, min, max, min_exclusive, max_exclusive,
    choices, count, unit and doc (present where they apply)."""
    return json.loads(_ntrailer.schema_json())
