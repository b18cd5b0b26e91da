"""stipple.metrics: rho and the radial spectrum of the project's metrics."""
import numpy as np
import pytest
import stipple


def hexagonal(rows=40, cols=40, spacing=1.0):
    y, x = np.mgrid[0:rows, 0:cols].astype(float)
    x = (x + 0.5 * (y % 2)) * spacing
    y = y * spacing * np.sqrt(3) / 2
    return np.column_stack([x.ravel(), y.ravel()])


def test_rho_of_a_hexagonal_lattice_is_one():
    points = hexagonal()
    domain = (-0.25, -np.sqrt(3) / 4, 39.75, 40 * np.sqrt(3) / 2 - np.sqrt(3) / 4)
    r = stipple.metrics.rho(points, domain=domain)
    assert r["rho_min"] == pytest.approx(1, abs=1e-6)
    assert r["rho_avg"] == pytest.approx(1, abs=1e-6)
    assert r["measured"] > 500


def test_rho_tells_blue_noise_from_white_noise():
    rng = np.random.default_rng(3)
    white = stipple.metrics.rho(rng.uniform(0, 256, (4000, 2)), domain=(0, 0, 256, 256))
    values = np.full((256, 256), 0.5, np.float32)
    blue = stipple.metrics.rho(stipple.sample(values, n=4000), importance=values)
    assert white["rho_min"] < 0.1
    assert blue["rho_min"] > 0.3 and blue["rho_avg"] > 0.75


def test_spectrum_of_white_noise_is_flat_and_of_the_sampler_low_at_low_frequency():
    rng = np.random.default_rng(5)
    white = stipple.metrics.spectrum(rng.uniform(0, 1, (4000, 2)), window=(0, 0, 1, 1))
    assert white["frequency"].shape == white["power"].shape == white["anisotropy_db"].shape
    assert 0.8 < np.mean(white["power"]) < 1.2
    values = np.full((300, 300), 0.5, np.float32)
    blue = stipple.metrics.spectrum(stipple.sample(values, n=8000), window=(0, 0, 300, 300))
    low = blue["frequency"] < 0.5
    assert blue["count"] == 8000
    assert np.mean(blue["power"][low]) < 0.2


def test_metrics_errors():
    with pytest.raises(stipple.Error, match="at least 2 points"):
        stipple.metrics.rho(np.zeros((1, 2)))
    with pytest.raises(ValueError, match="want \\(N, 2\\)"):
        stipple.metrics.spectrum(np.zeros((5, 3)))
