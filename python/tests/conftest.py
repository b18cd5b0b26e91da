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


@pytest.fixture(scope="session")
def camera_importance_exr(run_cli, tmp_path_factory):
    """The command line's own map of camera.png, through --save-importance (EXR keeps the floats
    exactly); made once: each such run loads the image module (about 0.8 s of CPU)."""
    folder = tmp_path_factory.mktemp("camera-importance")
    exr = folder / "importance.exr"
    run_cli(CAMERA, "-n", "10", "-o", folder / "x.csv", "--save-importance", exr)
    return exr


def csv_rows(points):
    """The lines `-o points.csv` writes for these points: x,y,radius with 4 decimals."""
    return [f"{p['x']:.4f},{p['y']:.4f},{p['radius']:.4f}" for p in points]
