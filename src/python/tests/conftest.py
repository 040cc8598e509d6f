"""Shared by the Python tests: the command line beside the module, and the source tree."""

import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get(
    "STOKESLUX_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
)
EXE = os.environ.get("STOKESLUX_EXE", os.path.join(SOURCE_DIR, "build", "src", "cli", "stokeslux"))


@pytest.fixture
def source_dir(monkeypatch):
    """Runs the test in the source tree, so that scene paths are the same for both."""
    monkeypatch.chdir(SOURCE_DIR)
    return SOURCE_DIR


def run_cli(*args, check=True):
    p = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"stokeslux {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


# Fields that depend on the clock (or on nothing but the machine): every other number of a
# run is a function of the scene, the seed and the histories. A check's `passed` folds in
# FOM_trend_ok (the figure of merit's drift over the run, timed): a trend near its bound
# flips it from run to run on a loaded machine (the paper room's dE at P22, 0.496 against
# 0.5), while its other parts (R_ok, VOV_ok, tail_slope_ok, R_decline_ok) are compared.
CLOCK_FIELDS = {"seconds", "histories_per_second", "FOM", "FOM_trend", "FOM_trend_ok", "passed"}


def without_clock(value):
    if isinstance(value, dict):
        return {k: without_clock(v) for k, v in value.items() if k not in CLOCK_FIELDS}
    if isinstance(value, list):
        return [without_clock(v) for v in value]
    return value


def cli_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)
