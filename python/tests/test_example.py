"""samples/python_example.py runs and writes its drawing and its plot."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_example_script_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, str(SOURCE_DIR / "samples" / "python_example.py"), str(tmp_path)],
                            capture_output=True, text=True, env=env, timeout=600)
    assert result.returncode == 0, result.stderr
    for name in ("camera.svg", "camera-points.png", "camera-metrics.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert "rho_min" in result.stdout
