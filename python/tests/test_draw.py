"""stipple.draw: the command line's drawings from the module's points."""
import numpy as np
import pytest
import stipple


@pytest.mark.parametrize("suffix,args,kwargs", [
    (".csv", (), {}),
    (".svg", (), {}),
    (".svg", ("--style", "strokes", "--width", "120mm"), {"style": "strokes", "width": "120mm"}),
    (".csv", ("--style", "dots", "--style-opt", "radius=1.5", "--page", "A5"),
     {"style_options": ["radius=1.5"], "page": "A5"}),
    (".svg", ("--invert",), {"invert": True}),
])
def test_draws_what_the_command_line_draws(run_cli, camera, tmp_path, suffix, args, kwargs):
    expected = tmp_path / ("cli" + suffix)
    run_cli(camera, "-n", "3000", "-o", expected, *args)
    filters = ["invert"] if kwargs.get("invert") else []
    values = stipple.importance(str(camera), filters)
    out = tmp_path / ("module" + suffix)
    marks = stipple.draw(stipple.sample(values, n=3000), values, path=str(out), **kwargs)
    assert marks == 3000
    assert out.read_bytes() == expected.read_bytes()


def test_plain_xy_points_take_the_maps_importance(tmp_path):
    values = np.full((100, 100), 0.5, np.float32)
    xy = np.array([[10.5, 20.5], [50, 50], [90, 10]])
    out = tmp_path / "xy.csv"
    assert stipple.draw(xy, values, path=str(out)) == 3
    rows = out.read_text().splitlines()
    assert rows[0] == "x,y,radius" and rows[1].startswith("10.5000,20.5000,")


def test_draw_errors(tmp_path):
    values = np.ones((10, 10), np.float32)
    with pytest.raises(stipple.Error, match="unknown output format"):
        stipple.draw(np.zeros((1, 2)), values, path=str(tmp_path / "x.bmp"))
    with pytest.raises(ValueError, match=r"points: shape \(3, 3\), want \(N, 2\)"):
        stipple.draw(np.zeros((3, 3)), values, path=str(tmp_path / "x.svg"))
    with pytest.raises(stipple.Error, match="points: point 0 is not finite"):
        stipple.draw(np.array([[np.nan, 1.0]]), values, path=str(tmp_path / "x.svg"))
    assert not any(tmp_path.iterdir())  # nothing written by a refused call
