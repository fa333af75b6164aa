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
