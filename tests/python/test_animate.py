"""tools/animate.py renders a short run as a GIF (several frames, the vehicle drawn)."""

import os
import subprocess
import sys

from PIL import Image

import ntrailer
from conftest import ROOT, config


def test_a_short_gif(tmp_path):
    ntrailer.run(config("paper/sim2"), set={"horizon": 2}, out=tmp_path / "run")
    gif = tmp_path / "sim2.gif"
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "animate.py"), str(tmp_path / "run"),
                        "-o", str(gif), "--fps", "4", "--speed", "1", "--dpi", "40"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "wrote" in p.stdout and "(9 frames)" in p.stdout
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames >= 2
        im.seek(0)
        first = im.convert("RGB").tobytes()
        im.seek(im.n_frames - 1)
        assert im.convert("RGB").tobytes() != first  # the vehicle moved


def test_a_bad_output_name_is_an_error(tmp_path):
    ntrailer.run(config("paper/sim2"), set={"horizon": 1}, out=tmp_path / "run")
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "animate.py"), str(tmp_path / "run"),
                        "-o", str(tmp_path / "x.avi")], capture_output=True, text=True)
    assert p.returncode == 2 and "expected a .mp4 or .gif" in p.stderr


FOOTPRINT = "plant.footprint={width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}"


def test_footprints_are_drawn_when_the_config_has_them(tmp_path):
    """A run with plant.footprint: the frames differ from the same run without it (the bodies are
    drawn), and the swept area is in the summary."""
    frames = {}
    for name, sets in (("bare", []), ("bodies", [FOOTPRINT])):
        r = ntrailer.run(config("paper/sim2"), set=["horizon=1"] + sets, out=tmp_path / name)
        gif = tmp_path / f"{name}.gif"
        p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "animate.py"), str(tmp_path / name),
                            "-o", str(gif), "--fps", "2", "--speed", "1", "--dpi", "40"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        with Image.open(gif) as im:
            frames[name] = im.convert("RGB").tobytes()
        if sets:
            assert r.summary["swept_area"] > 0
    assert frames["bare"] != frames["bodies"]
