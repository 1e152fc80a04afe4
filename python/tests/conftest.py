"""Shared fixtures: the command-line program (for parity tests) and a short protocol."""
import os
import pathlib
import shutil

import pytest

import traction

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> str:
    """The `traction` program of the same build (TRACTION_CLI, else build/traction)."""
    exe = os.environ.get("TRACTION_CLI") or str(ROOT / "build" / "traction")
    if not os.access(exe, os.X_OK):
        exe = shutil.which("traction") or exe
    assert os.access(exe, os.X_OK), f"no traction program at {exe}; set TRACTION_CLI"
    return exe


@pytest.fixture()
def quick() -> traction.Protocol:
    """The short protocol of the discovery tests (settle 1 s, ramp 2 s, hold 1 s)."""
    return traction.protocol("quick")
