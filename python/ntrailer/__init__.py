"""ntrailer from Python: runs, sweeps and results as NumPy arrays, trackers prototyped in Python.

    import ntrailer
    r = ntrailer.run("configs/paper/sim2.yaml", set={"horizon": 20})
    r.summary["e_norm_final"], r.timeseries["e_norm"], r.termination["reason"]

Functions: run, validate, plugins, schema, sweep, compare. Classes: Result, Tracker (subclass it
to write a tracker law in Python), Jet, InputError. Module ntrailer.math: sin, cos, atan2, ... on
float or Jet. See docs/python.md.
"""

import sys as _sys

from . import _ntrailer
from ._ntrailer import Jet, Tracker, math
from .batch import Table, compare, sweep
from .errors import InputError
from .runs import Result, plugins, run, schema, validate

_sys.modules[__name__ + ".math"] = math  # `import ntrailer.math` and `from ntrailer.math import sin`

__all__ = ["run", "validate", "plugins", "schema", "sweep", "compare", "Result", "Table", "Tracker", "Jet",
           "math", "InputError"]
