"""stipple.sample: the command line's points, exact counts, threads, the GIL."""
import threading
import time

import numpy as np
import pytest
import stipple
from conftest import csv_rows


def cli_points(run_cli, image, out, *args):
    run_cli(image, "-o", out, *args)
    lines = out.read_text().splitlines()
    assert lines[0] == "x,y,radius"
    return lines[1:]


@pytest.mark.parametrize("args,kwargs", [
    ((), {}),                                   # every default: 20000 points, table, 5 relaxations
    (("-n", "3000"), {"n": 3000}),
    (("-n", "3000", "--relax", "0", "--no-lut"), {"n": 3000, "relax": 0, "table": None}),
    (("-m", "2000"), {"magnitude": 2000}),
    (("-n", "4000", "--relax", "2", "--relax-step", "1.2", "-j", "1"),
     {"n": 4000, "relax": 2, "relax_step": 1.2, "threads": 1}),
])
def test_agrees_with_the_command_line_point_for_point(run_cli, camera, tmp_path, args, kwargs):
    expected = cli_points(run_cli, camera, tmp_path / "points.csv", *args)
    points = stipple.sample(stipple.importance(str(camera)), **kwargs)
    assert len(points) == len(expected) > 0
    assert csv_rows(points) == expected


def test_a_cropped_map_sampled_in_its_own_place_in_the_tiling(run_cli, camera, tmp_path):
    expected = cli_points(run_cli, camera, tmp_path / "points.csv", "--filter", "crop=x:100,y:60,width:300,height:200", "-n", "2000")
    values, domain = stipple.importance(str(camera), ["crop=x:100,y:60,width:300,height:200"], with_domain=True)
    assert values.shape == (200, 300)
    assert csv_rows(stipple.sample(values, n=2000, domain=domain)) == expected
    # Without its domain the crop is sampled as an image of its own: other points.
    assert csv_rows(stipple.sample(values, n=2000)) != expected


def ramp(width=400, height=300):
    return np.tile(np.linspace(0.02, 1, width, dtype=np.float32), (height, 1))


@pytest.mark.parametrize("n", [0, 1, 7, 1000, 12345, 50000])
def test_exact_count(n):
    points = stipple.sample(ramp(), n=n)
    assert len(points) == n
    assert points.dtype.names == ("x", "y", "importance", "level", "radius")
    assert np.all((points["x"] >= 0) & (points["x"] < 400) & (points["y"] >= 0) & (points["y"] < 300))


def test_per_point_values():
    values = ramp()
    points = stipple.sample(values, n=20000)
    # Darker pixels get more points at finer levels; the dots there are no larger than in light parts.
    dark, light = points["x"] > 300, points["x"] < 100
    assert dark.sum() > 3 * light.sum()
    assert points["level"][dark].mean() > points["level"][light].mean()
    assert np.all(points["radius"] > 0)
    assert np.all(points["importance"] > 0)


def test_float64_and_float32_give_the_same_points():
    values = ramp()
    assert np.array_equal(stipple.sample(values, n=3000), stipple.sample(values.astype(np.float64), n=3000))


def test_result_does_not_depend_on_threads():
    values = ramp(800, 600)  # 250000 points: the sampler's two bands, and the relaxation's chunks
    one = stipple.sample(values, n=250000, threads=1)
    assert np.array_equal(one, stipple.sample(values, n=250000, threads=2))


def progress_during(call):
    """How far a second Python thread counts while `call` runs in this one."""
    count, stop = [0], threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    worker = threading.Thread(target=counter)
    worker.start()
    time.sleep(0.05)  # the worker is running
    before = count[0]
    result = call()
    during = count[0] - before
    stop.set()
    worker.join()
    return result, during


def test_gil_is_released_while_sampling_and_the_result_is_the_same():
    # One scope releases the GIL around sampling and relaxation alike: sampling alone, with
    # enough points to last a while, shows it (the counter's slice outside the call is fixed).
    values = ramp(2000, 1500)
    released, counted_released = progress_during(lambda: stipple.sample(values, n=1000000, relax=0, threads=1))
    held, counted_held = progress_during(lambda: stipple._sample_holding_gil(values, n=1000000, relax=0, threads=1))
    assert np.array_equal(released, held)
    # Holding the GIL, the counter stands still (the measurement works); released, it runs on.
    assert counted_released > 10000
    assert counted_released > 20 * (counted_held + 1)


def test_no_copy_for_c_contiguous_float32():
    values = np.ascontiguousarray(ramp())
    stipple.sample(values, n=100)
    assert stipple._last_sampled_pointer() == values.ctypes.data
    rows = values[50:250]  # a view of whole rows: still one stride, still no copy
    stipple.sample(rows, n=100)
    assert stipple._last_sampled_pointer() == rows.ctypes.data
    for copied in (values.astype(np.float64), np.asfortranarray(values), values[:, ::2]):
        stipple.sample(copied, n=100)
        assert stipple._last_sampled_pointer() != copied.ctypes.data


def test_same_points_for_a_strided_view_as_for_its_copy():
    values = ramp()
    view = values[20:220]
    assert not np.shares_memory(view, view.copy())
    assert np.array_equal(stipple.sample(view, n=2000), stipple.sample(view.copy(), n=2000))


@pytest.mark.parametrize("bad,error,message", [
    (np.full((20, 30), np.nan, np.float32), stipple.Error,
     "importance: value nan at row 0, column 0: importance must be finite and >= 0"),
    (np.pad(np.full((1, 1), np.inf), ((3, 0), (5, 0))), stipple.Error,
     "importance: value inf at row 3, column 5: importance must be finite and >= 0"),
    (np.full((4, 4), -0.5, np.float32), stipple.Error,
     "importance: value -0.5 at row 0, column 0: importance must be finite and >= 0"),
    (np.ones((20, 30), np.int32), TypeError, "importance: dtype int32, want float32 or float64"),
    (np.ones((20, 30), np.float16), TypeError, "importance: dtype float16, want float32 or float64"),
    (np.ones((20, 30, 3), np.float32), ValueError, "importance: shape (20, 30, 3), want a 2-D array (rows, columns)"),
    (np.ones(30, np.float32), ValueError, "importance: shape (30,), want a 2-D array (rows, columns)"),
    (np.ones((0, 30), np.float32), ValueError, "importance: empty array (0, 30)"),
])
def test_bad_arrays(bad, error, message):
    with pytest.raises(error) as caught:
        stipple.sample(bad, n=10)
    assert str(caught.value) == message


@pytest.mark.parametrize("kwargs,message", [
    ({"n": 10, "magnitude": 3.0}, "n (--points) excludes magnitude (--magnitude)"),
    ({"n": 200000000}, "n (--points): value 200000000 not in range 0 to 100000000"),
    ({"n": -5}, "n (--points): value -5 not in range 0 to 100000000"),
    ({"magnitude": -1.0}, "magnitude (--magnitude): '-1': want a number above 0 and at most 1e+300"),
    ({"magnitude": float("nan")}, "magnitude (--magnitude): 'nan': want a number above 0 and at most 1e+300"),
    ({"relax": 2000}, "relax (--relax): value 2000 not in range 0 to 1000"),
    ({"relax_step": 3.0}, "relax_step (--relax-step): value 3 not in range 1 to 1.9"),
    ({"domain": (0, 0, 0)}, "domain: want (reference_size > 0, origin_x, origin_y), all finite"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(stipple.Error) as caught:
        stipple.sample(ramp(), **kwargs)
    assert str(caught.value) == message


def test_a_table_file_gives_the_command_lines_message(run_cli, camera, tmp_path):
    missing = tmp_path / "missing.txt"
    cli = run_cli(camera, "-o", tmp_path / "x.csv", "--lut", missing, check=False)
    assert cli.returncode != 0
    with pytest.raises(stipple.Error) as caught:
        stipple.sample(ramp(), table=str(missing))
    assert "stipple: " + str(caught.value) == cli.stderr.strip()


def test_zero_importance_warns_and_gives_no_points():
    with pytest.warns(UserWarning, match="importance is zero everywhere"):
        assert len(stipple.sample(np.zeros((50, 50), np.float32), n=100)) == 0
