"""Shared fixtures: the command line built beside the module, and the project's sample photo."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("STIPPLE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CAMERA = SOURCE_DIR / "samples" / "camera.png"


@pytest.fixture(scope="session")
def stipple_exe():
    exe = os.environ.get("STIPPLE_EXE")
    if not exe:
        pytest.fail("STIPPLE_EXE is not set: run these tests through ctest")
    return exe


@pytest.fixture(scope="session")
def run_cli(stipple_exe):
    """Runs the command line; returns the CompletedProcess (stdout and stderr as text)."""

    def run(*args, check=True):
        result = subprocess.run([stipple_exe, *map(str, args)], capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"stipple {' '.join(map(str, args))} failed: {result.stderr}")
        return result

    return run


@pytest.fixture(scope="session")
def camera():
    return CAMERA


def csv_rows(points):
    """The lines `-o points.csv` writes for these points: x,y,radius with 4 decimals."""
    return [f"{p['x']:.4f},{p['y']:.4f},{p['radius']:.4f}" for p in points]
