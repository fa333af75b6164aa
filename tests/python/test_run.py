"""ntrailer.run reproduces the CLI: summary, time series (bitwise), resolved config; Sim2's β(60)
is the closed form of Section 4."""

import math
import os

import numpy as np

import ntrailer
from conftest import config, read_csv, read_json


TIMING = ("wall_s", "controller_step_median_s", "controller_step_max_s")


def without_wall(summary):
    return {k: v for k, v in summary.items() if k not in TIMING}


def test_sim2_summary_equals_the_cli(sim2_cli):
    r = ntrailer.run(config("paper/sim2"))
    assert r.out is None
    assert without_wall(r.summary) == without_wall(read_json(sim2_cli / "summary.json"))
    assert r.summary["status"] == "ok" and r.termination["reason"] == "ok"


def test_sim2_ends_on_the_closed_form_of_section_4():
    # |β_is| = π/2 − arctan(r_i/L_i), r_i² = r_t² + L_N² + … + L_{i+1}², sgn β_is = sgn(σ ω_t) = −1.
    r_t, L = 0.2 / 0.15, [0.25, 0.25, 0.25]
    radii = [math.sqrt(r_t**2 + sum(l**2 for l in L[i + 1:])) for i in range(3)]
    beta_s = [-(math.pi / 2 - math.atan(r / l)) for r, l in zip(radii, L)]
    assert np.allclose(beta_s, [-0.17929, -0.18224, -0.18535], atol=5e-6)
    r = ntrailer.run(config("paper/sim2"))
    assert np.max(np.abs(np.array(r.summary["beta_final"]) - beta_s)) < 1e-8
    assert abs(r.timeseries["t"][-1] - 60.0) < 1e-12
    assert np.max(np.abs([r.timeseries[f"beta_{i}"][-1] - beta_s[i - 1] for i in (1, 2, 3)])) < 1e-8


def test_timeseries_columns_equal_the_csv_bitwise(sim2_cli):
    r = ntrailer.run(config("paper/sim2"))
    csv = read_csv(sim2_cli / "timeseries.csv")
    assert list(r.timeseries) == list(csv)
    for name, text in csv.items():
        column = r.timeseries[name]
        assert column.dtype == np.float64 and column.ndim == 1 and len(column) == 6001
        expected = np.array([float(x) for x in text])  # %.17g reads back exactly
        assert np.array_equal(column.view(np.uint64), expected.view(np.uint64)), name


def test_out_writes_the_cli_files(tmp_path, sim2_cli):
    r = ntrailer.run(config("paper/sim2"), out=tmp_path / "run")
    assert r.out == str(tmp_path / "run")
    for f in ("config.yaml", "timeseries.csv"):
        with open(tmp_path / "run" / f) as a, open(sim2_cli / f) as b:
            assert a.read() == b.read(), f
    assert without_wall(read_json(tmp_path / "run" / "summary.json")) == without_wall(r.summary)
    with open(tmp_path / "run" / "config.yaml") as f:
        assert f.read() == r.config_yaml


def test_resolved_config_as_a_dict_runs_the_same():
    r = ntrailer.run(config("paper/sim2"), set={"horizon": 5})
    c = r.config
    assert c["horizon"] == 5 and c["controller"]["gains"] == [50, 20, 5]
    assert c["controller"]["tracker"]["plugin"] == "vfo" and c["controller"]["tracker"]["params"]["k_a"] == 2
    assert c["simulation"]["tolerance"] == 1e-10 and isinstance(c["simulation"]["substeps"], int)
    again = ntrailer.run(c)
    assert again.name == "sim2"
    assert without_wall(again.summary) == without_wall(r.summary)
    assert np.array_equal(again.timeseries["e_norm"], r.timeseries["e_norm"])


def test_set_as_strings_and_as_a_dict_agree():
    a = ntrailer.run(config("paper/sim1"), set=["horizon=3", "controller.gains=[40, 20, 5]",
                                                "reference.initial.theta=pi/3"])
    b = ntrailer.run(config("paper/sim1"), set={"horizon": 3, "controller.gains": [40, 20, 5],
                                                "reference.initial.theta": "pi/3"})
    assert a.config["controller"]["gains"] == [40, 20, 5]
    assert a.config["reference"]["initial"]["theta"] == math.pi / 3
    assert without_wall(a.summary) == without_wall(b.summary)


def test_an_early_end_is_a_result_with_its_termination():
    r = ntrailer.run(config("paper/sim2"), set={"simulation.jackknife_limit": 0.05})
    assert r.termination["reason"] == "jack_knife"
    assert r.termination["joint"] in (1, 2, 3) and r.termination["time"] == r.summary["t_end"]
    assert r.summary["t_end"] < 60 and len(r.timeseries["t"]) < 6001


def test_validate_returns_the_resolved_config():
    c = ntrailer.validate(config("paper/sim1"), set={"controller.tracker": {"plugin": "kanayama"}})
    assert c["controller"]["tracker"]["plugin"] == "kanayama"
    assert os.path.basename(c["controller"]["estimators"][0]["plugin"]) == "filtered"


def test_ctrl_c_stops_a_run(tmp_path):
    import signal
    import threading
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        ntrailer.run(config("paper/sim1"), set={"horizon": 6000}, out=tmp_path)  # minutes if not stopped
        raise AssertionError("not interrupted")
    except KeyboardInterrupt:
        pass
    finally:
        timer.cancel()
    assert not (tmp_path / "summary.json").exists()  # stopped during the run, not after it
    assert (tmp_path / "timeseries.csv.partial").exists()
