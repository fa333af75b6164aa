"""A tracker written in Python (examples/python/vfo_tracker.py: VFO's law) reproduces the C++ VFO,
with the filtered and with the analytic (exact, Jet) β̇ estimator; Jet and ntrailer.math."""

import math
import os
import sys

import numpy as np
import pytest

import ntrailer
from conftest import ROOT, config

sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
from vfo_tracker import PyVfo  # noqa: E402

# The exact β̇ (Lie derivative along the desired flow, by Jets), saturated at 0.5 rad/s as in
# docs/estimators.md (unsaturated it jack-knifes Sim1 with the C++ VFO too).
ANALYTIC = {"controller.estimators": {"plugin": "analytic", "params": {"limit": 0.5}}}


def max_difference(a, b):
    assert list(a.timeseries) == list(b.timeseries)
    return max(float(np.max(np.abs(a.timeseries[k] - b.timeseries[k]))) for k in a.timeseries)


def test_python_vfo_reproduces_sim1_with_the_filtered_estimator():
    cpp = ntrailer.run(config("paper/sim1"))
    py = ntrailer.run(config("paper/sim1"), tracker=PyVfo(k_a=2, k_p=1))
    assert py.termination["reason"] == "ok" and len(py.timeseries["t"]) == 6001
    assert max_difference(py, cpp) <= 1e-12  # every column, the signals tracker.theta_a, tracker.e_a too
    assert {"tracker.theta_a", "tracker.e_a", "omega_d_N"} <= set(py.timeseries)
    assert abs(py.summary["e_norm_final"] - cpp.summary["e_norm_final"]) <= 1e-12
    assert py.config_yaml.startswith("# controller.tracker: the law of the Python tracker PyVfo")


def test_python_vfo_works_with_the_analytic_estimator():
    cpp = ntrailer.run(config("paper/sim1"), set={**ANALYTIC, "horizon": 10})
    py = ntrailer.run(config("paper/sim1"), set={**ANALYTIC, "horizon": 10}, tracker=PyVfo())
    assert py.termination["reason"] == "ok"
    assert max_difference(py, cpp) <= 1e-12
    other = ntrailer.run(config("paper/sim1"), set={**ANALYTIC, "horizon": 10}, tracker=PyVfo(k_a=3))
    assert max_difference(other, cpp) > 1e-6  # the Python gains are the ones used


def test_an_exception_in_the_law_is_raised_after_the_run():
    class Broken(PyVfo):
        def law(self, inp, ctx):
            if inp.t > 0.5:
                raise ZeroDivisionError("on purpose")
            return super().law(inp, ctx)

    with pytest.raises(ZeroDivisionError, match="on purpose"):
        ntrailer.run(config("paper/sim2"), set={"horizon": 2}, tracker=Broken())


def test_a_wrong_return_or_slot_raises():
    class NoTuple(ntrailer.Tracker):
        def law(self, inp, ctx):
            return 1.0

    with pytest.raises(TypeError, match=r"law\(\) must return \(omega, v\)"):
        ntrailer.run(config("paper/sim2"), set={"horizon": 1}, tracker=NoTuple())

    class BadSlot(PyVfo):
        def memory_size(self):
            return 0

    with pytest.raises(IndexError, match="Atan2c slot 0 outside"):
        ntrailer.run(config("paper/sim2"), set={"horizon": 1}, tracker=BadSlot())


def test_jet_arithmetic_and_math_dispatch():
    t = ntrailer.Jet.variable(0.3, 4)
    assert t.order == 4 and t.coefficients == [0.3, 1.0, 0.0, 0.0, 0.0]
    s = ntrailer.math.sin(2.0 * t + 1.0)  # sin(2τ + 1): d^k = 2^k sin^(k)(2·0.3 + 1)
    x = 2 * 0.3 + 1
    expected = [math.sin(x), 2 * math.cos(x), -4 * math.sin(x), -8 * math.cos(x), 16 * math.sin(x)]
    assert np.allclose([s.derivative(k) for k in range(5)], expected, rtol=1e-14, atol=1e-14)
    assert isinstance(ntrailer.math.sin(0.5), float) and ntrailer.math.sin(0.5) == math.sin(0.5)
    q = (t * t - 1) / (t + 2)
    assert math.isclose(q.value, (0.09 - 1) / 2.3) and q.order == 4
    a = ntrailer.math.atan2(ntrailer.math.sin(t), ntrailer.math.cos(t))  # = τ
    assert np.allclose(a.coefficients, t.coefficients, atol=1e-15)
    sn, cs = ntrailer.math.sin_cos(t)
    assert np.allclose((sn * sn + cs * cs).coefficients, [1, 0, 0, 0, 0], atol=1e-15)
    assert t < 1.0 and 0.0 < t and (-t).value == -0.3
    with pytest.raises(TypeError):
        ntrailer.math.sin("x")


def test_a_python_tracker_with_a_continuous_state():
    class Clocked(PyVfo):
        """VFO plus a state x_c with ẋ_c = 1 from x_c(0) = 5 (so x_c = 5 + τ), logged on floats."""

        def __init__(self):
            super().__init__()
            self.seen = []

        def state_size(self):
            return 1

        def initial_state(self, inp):
            return [5.0 + inp.t]

        def law(self, inp, ctx):
            ctx.set_state_dot(0, 1.0)  # a plain number, also when the law runs on Jets
            if isinstance(inp.t, float):
                self.seen.append((inp.t, ctx.state(0)))
            return super().law(inp, ctx)

    tracker = Clocked()
    r = ntrailer.run(config("paper/sim1"), set={**ANALYTIC, "horizon": 1}, tracker=tracker)
    assert r.termination["reason"] == "ok" and len(tracker.seen) == 1001  # samples at 0, h, ..., 1 s
    assert max(abs(x - (5.0 + t)) for t, x in tracker.seen) < 1e-12
    cpp = ntrailer.run(config("paper/sim1"), set={**ANALYTIC, "horizon": 1})
    assert max_difference(r, cpp) <= 1e-12  # the state does not enter the law


def test_a_tracker_without_a_law_or_with_a_wrong_state_raises():
    class NoLaw(ntrailer.Tracker):
        pass

    with pytest.raises(TypeError, match="must define law"):
        ntrailer.run(config("paper/sim2"), set={"horizon": 1}, tracker=NoLaw())

    class WrongState(PyVfo):
        def state_size(self):
            return 2

        def initial_state(self, inp):
            return [0.0]

    with pytest.raises(TypeError, match=r"initial_state\(\) returned 1 values, state_size\(\) is 2"):
        ntrailer.run(config("paper/sim2"), set={"horizon": 1}, tracker=WrongState())
