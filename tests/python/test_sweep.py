"""ntrailer.sweep returns the CLI sweep's runs.csv; ntrailer.compare its table.csv."""

import numpy as np
import pytest

import ntrailer
from conftest import ROOT, read_csv, run_cli

SPEC = {"base": "configs/paper/sim2.yaml", "name": "py-sweep", "set": ["horizon=2"],
        "grid": {"controller.gains.0": [30, 50], "controller.tracker.params.k_p": [0.5, 1.0]}}


def same_cells(table, csv):
    """Every cell of the table equals the CSV's text read back (the timing fields aside)."""
    assert list(table) == list(csv)
    for name, text in csv.items():
        if name in ("wall_s", "controller_step_median_s", "controller_step_max_s"):
            continue
        column = table[name]
        if column.dtype.kind == "f":
            expected = np.array([float(x) if x else np.nan for x in text])
            assert np.array_equal(column, expected, equal_nan=True), name
        elif column.dtype.kind in "iu":
            assert [int(x) for x in text] == column.tolist(), name
        else:
            assert text == column.tolist(), name


@pytest.fixture(scope="module")
def cli_sweep(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep")
    spec = folder / "spec.yaml"
    spec.write_text(ntrailer._ntrailer.yaml_text(dict(SPEC, base=f"{ROOT}/configs/paper/sim2.yaml"), False))
    run_cli("sweep", str(spec), "--out", str(folder / "out"), "--jobs", "2")
    return spec, read_csv(folder / "out" / "runs.csv")


def test_sweep_of_a_file_equals_the_cli(cli_sweep, tmp_path):
    spec, csv = cli_sweep
    table = ntrailer.sweep(spec, jobs=2, out=tmp_path / "again", progress=False, as_pandas=False, keep_runs=True)
    assert table.rows == 4
    same_cells(table, csv)
    assert (tmp_path / "again" / "runs.csv").exists()
    assert len(list((tmp_path / "again" / "runs").glob("*/summary.json"))) == 4


def test_sweep_of_a_dict_equals_the_cli(cli_sweep, monkeypatch):
    monkeypatch.chdir(ROOT)  # the dict's base is relative to the current folder
    table = ntrailer.sweep(SPEC, jobs=2, progress=False, as_pandas=False)
    same_cells(table, cli_sweep[1])
    assert table["status"].tolist() == ["ok"] * 4


def test_a_sweep_of_invalid_runs_says_so():
    spec = dict(SPEC, base=f"{ROOT}/configs/paper/sim2.yaml", grid={"controller.gains.0": [-1]})
    with pytest.warns(UserWarning, match="not simulated"):  # the CLI's exit status 3
        table = ntrailer.sweep(spec, progress=False, as_pandas=False)
    assert table.rows == 1 and table["status"][0] != "ok"


def test_an_invalid_sweep_raises():
    with pytest.raises(ntrailer.InputError, match="no such config"):
        ntrailer.sweep({"base": "no/such.yaml", "grid": {"horizon": [1]}}, progress=False)


def test_compare_returns_the_table(tmp_path):
    table = ntrailer.compare(f"{ROOT}/configs/paper/sim2.yaml", variants={"k1 30": {"controller.gains.0": 30},
                             "k1 50": []}, set={"horizon": 2}, out=tmp_path, progress=False, as_pandas=False)
    assert table.rows == 2
    same_cells(table, read_csv(tmp_path / "table.csv"))


def test_zipped_axes_and_a_gridded_plugin_block_give_numeric_columns(monkeypatch):
    monkeypatch.chdir(ROOT)
    table = ntrailer.sweep({"base": "configs/paper/sim2.yaml", "set": ["horizon=1"], "grid": {
        "controller.tracker": [{"plugin": "vfo", "params": {"k_a": 2}}, {"plugin": "kanayama", "params": {"k_y": 3}}],
        "k12": {"zip": {"controller.gains.0": [40, 60], "controller.gains.1": [16, 24]}}}},
        jobs=2, progress=False, as_pandas=False)
    assert table.rows == 4  # 2 trackers x 2 zipped gain pairs, not 2 x 2 x 2
    assert table["controller.tracker.plugin"].tolist() == ["vfo", "vfo", "kanayama", "kanayama"]
    assert table["controller.tracker.params.k_a"].dtype == np.float64
    assert np.array_equal(table["controller.tracker.params.k_a"], [2, 2, np.nan, np.nan], equal_nan=True)
    assert np.array_equal(table["controller.tracker.params.k_y"], [np.nan, np.nan, 3, 3], equal_nan=True)
    assert table["controller.gains.0"].tolist() == [40, 60, 40, 60]
    assert table["controller.gains.1"].tolist() == [16, 24, 16, 24]
    assert table.points is None  # one run per grid point
    with pytest.raises(ntrailer.InputError, match="zipped keys vary together"):
        ntrailer.sweep({"base": "configs/paper/sim2.yaml", "grid": {
            "k": {"zip": {"controller.gains.0": [40, 60], "controller.gains.1": [16]}}}}, progress=False)


def test_per_grid_point_statistics_over_random_starts(monkeypatch):
    monkeypatch.chdir(ROOT)
    table = ntrailer.sweep({"base": "configs/paper/sim2.yaml", "set": ["horizon=8"], "seed": 3, "samples": 4,
                            "grid": {"controller.gains.2": [5, 0.5]},
                            "random": {"plant.initial.x": {"uniform": [-0.3, 0.3]}},
                            "success": {"below": 0.2}}, jobs=2, progress=False, as_pandas=False)
    points = table.points
    assert points["controller.gains.2"].tolist() == [5, 0.5] and points["runs"].tolist() == [4, 4]
    for i, k3 in enumerate([5, 0.5]):
        mine = table["controller.gains.2"] == k3
        ok = mine & (table["termination"] == "ok")
        good = ok & (table["e_norm_tail_max"] < 0.2)
        assert points["ok"][i] == ok.sum() and points["success"][i] == good.sum()
        assert points["success_rate"][i] == good.sum() / 4
        if ok.any():
            assert points["e_norm_tail_max_p50"][i] == pytest.approx(np.median(table["e_norm_tail_max"][ok]), rel=1e-15)
        else:  # no ok run: no quantiles
            assert np.isnan(points["e_norm_tail_max_p50"][i])
    assert points["success_rate"][0] == 1.0 > points["success_rate"][1]  # k_3 = 0.5 jack-knifes
