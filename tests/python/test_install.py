"""`cmake --install` puts a working package into the prefix's Python path (plugins and the CLI
found relative to it, not in the build tree)."""

import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("NTRAILER_BUILD_DIR")


@pytest.mark.skipif(not BUILD, reason="needs NTRAILER_BUILD_DIR (set by ctest)")
def test_the_installed_package_runs(tmp_path):
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(tmp_path)], check=True, capture_output=True)
    site = next(p for p in (tmp_path / "lib").glob("python3*/*-packages") if (p / "ntrailer").is_dir())
    code = ("import ntrailer, ntrailer.batch as b; r = ntrailer.run(CONFIG, set={'horizon': 1}); "
            "print(r.termination['reason'], ntrailer.plugins()[0]['file'], b.cli(), ntrailer.__file__)")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "NTRAILER_CLI", "NTRAILER_PLUGIN_PATH")}
    env["PYTHONPATH"] = str(site)
    config = os.path.abspath("configs/paper/sim2.yaml")
    out = subprocess.run([sys.executable, "-c", code.replace("CONFIG", repr(config))], env=env, cwd=tmp_path,
                         capture_output=True, text=True, check=True).stdout.split()
    assert out[0] == "ok"
    assert out[1].startswith(str(tmp_path / "lib" / "ntrailer" / "plugins"))
    assert out[2] == str(tmp_path / "bin" / "ntrailer")
    assert out[3].startswith(str(site))
