"""Invalid input raises ntrailer.InputError with the CLI's message, the key path and the place."""

import pytest

import ntrailer
from conftest import config, run_cli


def cli_error(*args):
    p = run_cli(*args, check=False)
    assert p.returncode == 2
    return p.stderr.strip().removeprefix("error: ")


def test_a_set_error_names_the_key_path_as_the_cli_does():
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(config("paper/sim2"), set={"controller.gains.0": -1})
    assert e.value.key_path == "controller.gains.0"
    assert e.value.set == "controller.gains.0"
    assert "must be > 0" in e.value.message
    assert str(e.value) == cli_error("run", config("paper/sim2"), "--set", "controller.gains.0=-1")
    assert isinstance(e.value, ValueError)


def test_an_unknown_key_set_as_a_string():
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(config("paper/sim2"), set=["controller.gainz=3"])
    assert e.value.key_path == "controller.gainz"
    assert "unknown key 'gainz'" in e.value.message
    assert str(e.value) == cli_error("validate", config("paper/sim2"), "--set", "controller.gainz=3")


def test_a_malformed_set():
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(config("paper/sim2"), set=["horizon"])
    assert "expected KEY.PATH=VALUE" in str(e.value)
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(config("paper/sim2"), set={"controller.gains.7": 1})
    assert e.value.set == "controller.gains.7" and "not an index" in e.value.message


def test_an_error_in_a_file_gives_file_and_line(tmp_path):
    with open(config("paper/sim2")) as f:
        text = f.read().replace("gains: [50, 20, 5]", "gains: [50, oops, 5]")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = 1 + text.splitlines().index("  gains: [50, oops, 5]")
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(bad)
    assert (e.value.file, e.value.line, e.value.key_path) == (str(bad), line, "controller.gains.1")
    assert e.value.column > 1
    assert str(e.value) == cli_error("run", str(bad), "--out", str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()


def test_an_error_in_a_dict_config_names_the_dict():
    c = ntrailer.validate(config("paper/sim2"))
    c["plant"]["lengths"] = [0.25, -0.25, 0.25]
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(c)
    assert e.value.file == "<dict>" and e.value.key_path == "plant.lengths.1"
    assert isinstance(e.value.line, int)


def test_an_unknown_plugin_parameter():
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run(config("paper/sim2"), set={"controller.tracker.params.k_q": 1})
    assert e.value.key_path == "controller.tracker.params.k_q"
    assert "declared: k_a k_p" in e.value.message


def test_a_config_of_the_wrong_type():
    with pytest.raises(TypeError):
        ntrailer.run(42)
    with pytest.raises(TypeError):
        ntrailer.run(config("paper/sim2"), set={"horizon": object()})


def test_errors_without_a_key():
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run("no/such.yaml")
    assert (e.value.file, e.value.key_path) == ("no/such.yaml", None) and "cannot open" in e.value.message
    with pytest.raises(ntrailer.InputError) as e:
        ntrailer.run({"horizon": 1})
    assert (e.value.file, e.value.line, e.value.key_path) == ("<dict>", 1, None)
    assert e.value.message == "missing required key 'plant'"
