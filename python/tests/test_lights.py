"""stipple.lights: the environment-map lights of `stipple lights`, as arrays."""
import csv

import numpy as np
import stipple


def test_lights_agree_with_the_command_line(run_cli, camera, camera_importance_exr, tmp_path):
    exr = camera_importance_exr
    out = tmp_path / "lights.csv"
    run_cli("lights", exr, "-n", "50", "-o", out)
    with open(out) as f:
        rows = [[float(v) for v in row.values()] for row in csv.DictReader(f)]
    expected = np.array(rows)
    from_file = stipple.lights(str(exr), n=50)
    # The same map as an array: no file between them.
    from_array = stipple.lights(stipple.importance(str(camera)), n=50)
    for lights in (from_file, from_array):
        got = np.hstack([lights["direction"], lights["rgb"], lights["solid_angle"][:, None]])
        assert got.shape == (50, 7)
        np.testing.assert_allclose(got, expected, rtol=2e-8, atol=1e-12)


def test_a_sun_in_the_sky():
    sky = np.full((64, 128, 3), 0.2, np.float32)
    sky[10:14, 40:44] = (500, 450, 400)
    lights = stipple.lights(sky, n=40)
    assert lights["direction"].shape == (40, 3)
    np.testing.assert_allclose(np.linalg.norm(lights["direction"], axis=1), 1, rtol=1e-9)
    # The lights' powers add up to the map's, and the sphere's 4 pi (to the pixels' midpoint rule) is shared out.
    np.testing.assert_allclose(lights["rgb"].sum(axis=0), lights["total_rgb"], rtol=1e-6)
    np.testing.assert_allclose(lights["solid_angle"].sum(), 4 * np.pi, rtol=1e-3)  # pixel sums of sin(theta)
    near_sun = (lights["pixel"][:, 0] > 36) & (lights["pixel"][:, 0] < 48) & (lights["pixel"][:, 1] < 18)
    assert near_sun.sum() >= 10  # most lights where most power is


def test_lights_errors():
    import pytest
    with pytest.raises(ValueError, match=r"envmap: shape \(4, 4, 2\)"):
        stipple.lights(np.ones((4, 4, 2), np.float32))
    with pytest.raises(stipple.Error, match=r"n \(--lights\): value 0 not in range 1 to 1000000"):
        stipple.lights(np.ones((4, 8, 3), np.float32), n=0)
    with pytest.raises(stipple.Error, match="envmap: value nan"):
        stipple.lights(np.full((4, 8, 3), np.nan, np.float32))
