"""ntrailer.plugins lists what `ntrailer plugins` lists, with the parameter specs; ntrailer.schema
is `ntrailer schema --json`."""

import pytest

import ntrailer
from conftest import run_cli


def test_every_plugin_of_the_cli_with_its_specs():
    listed = ntrailer.plugins()
    text = run_cli("plugins").stdout
    for p in listed:
        assert f"{p['kind']} {p['name']} {p['version']}\n" in text
        assert f"file: {p['file']}\n" in text and f"interface: {p['interface']}\n" in text
        for s in p["parameters"]:
            assert s["describe"] in text
    names = {(p["kind"], p["name"]) for p in listed}
    assert {("tracker", "vfo"), ("tracker", "kanayama"), ("estimator", "filtered"), ("estimator", "analytic")} <= names
    assert len(names) == text.count("\n  file: ")


def test_the_specs_are_structured():
    vfo = next(p for p in ntrailer.plugins() if p["name"] == "vfo")
    k_a = next(s for s in vfo["parameters"] if s["name"] == "k_a")
    assert k_a["type"] == "real" and k_a["default"] == "2"
    assert k_a["min"] == 0 and k_a["min_exclusive"] and k_a["max"] is None
    assert vfo["file"].endswith("libntrailer_tracker_vfo.so")
    assert vfo["interface"].startswith("ntrailer.tracker/") and isinstance(vfo["capabilities"], list)


def test_a_bad_file_on_the_plugin_path_is_a_warning(tmp_path):
    (tmp_path / "libntrailer_tracker_broken.so").write_text("not a library")
    with pytest.warns(UserWarning, match="not loaded: .*libntrailer_tracker_broken.so"):
        listed = ntrailer.plugins(tmp_path)
    assert "vfo" in {p["name"] for p in listed}


def test_the_schema_is_the_cli_schema():
    import json
    s = ntrailer.schema()
    assert s == json.loads(run_cli("schema", "--json").stdout)
    horizon = next(k for k in s["keys"] if k["path"] == "horizon")
    assert horizon["default"] == 60 and horizon["min"] == 0 and horizon["min_exclusive"]
    assert {"controller.gains", "controller.tracker", "simulation.substeps"} <= {k["path"] for k in s["keys"]}
