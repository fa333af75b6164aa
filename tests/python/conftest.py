"""Shared helpers of the Python module's tests: the repository, the CLI, its output read back."""

import csv
import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def config(name):
    """A config of the repository, e.g. config("paper/sim2")."""
    return os.path.join(ROOT, "configs", name + ".yaml")


def cli_path():
    return os.environ.get("NTRAILER_CLI") or os.path.join(ROOT, "build", "bin", "ntrailer")


def run_cli(*args, check=True):
    """Runs the ntrailer executable; returns the CompletedProcess (text)."""
    return subprocess.run([cli_path(), *args], capture_output=True, text=True, check=check)


def read_csv(path):
    """{column: list of str} of a CSV file with a header (cells exactly as written)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def read_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture(scope="session")
def sim2_cli(tmp_path_factory):
    """`ntrailer run configs/paper/sim2.yaml --out DIR`: DIR."""
    out = tmp_path_factory.mktemp("sim2")
    run_cli("run", config("paper/sim2"), "--out", str(out))
    return out
