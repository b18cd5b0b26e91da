"""stipple.importance: the map the command line samples, with its filter chain and its messages."""
import numpy as np
import pytest
import stipple


def saved_importance(run_cli, camera, tmp_path, *args):
    """The command line's own map, through --save-importance (EXR keeps the floats exactly)."""
    exr = tmp_path / "importance.exr"
    run_cli(camera, "-n", "10", "-o", tmp_path / "x.csv", "--save-importance", exr, *args)
    return exr


@pytest.mark.parametrize("filters", [[], ["gamma=1.8"], ["none"], ["resize=0.5"]])
def test_the_map_the_command_line_samples(run_cli, camera, tmp_path, request, filters):
    args = [a for f in filters for a in ("--filter", f)]
    exr = saved_importance(run_cli, camera, tmp_path, *args) if filters else request.getfixturevalue(
        "camera_importance_exr")
    values = stipple.importance(str(camera), filters)
    assert values.dtype == np.float32 and values.ndim == 2 and values.flags.c_contiguous
    # Read back through the same reader with defaults off: the EXR's floats are the importance.
    raw = 1 - stipple.importance(str(exr), ["none"])
    assert np.array_equal(values, raw) or np.max(np.abs(values - raw)) < 1e-6


def test_tone_and_colour(camera):
    linear = stipple.importance(str(camera))
    perceptual = stipple.importance(str(camera), tone="perceptual")
    assert perceptual.mean() < linear.mean()  # 1 - the sRGB value: lighter mid-tones
    inks = stipple.importance(str(camera), color="cmyk")
    assert sorted(inks) == ["black", "cyan", "magenta", "yellow"]
    with_domain = stipple.importance(str(camera), color="rgb", with_domain=True)
    domains = {name: domain for name, (_, domain) in with_domain.items()}
    assert len(set(domains.values())) == 3  # each ink on its own part of the tiling


@pytest.mark.parametrize("args,kwargs", [
    ((), {}),
    (("--filter", "bogus"), {"filters": ["bogus"]}),
    (("--filter", "gamma=-2"), {"filters": ["gamma=-2"]}),
])
def test_errors_are_the_command_lines_lines(run_cli, camera, tmp_path, args, kwargs):
    path = str(tmp_path / "missing.png") if not args else str(camera)
    cli = run_cli(path, "-o", tmp_path / "x.csv", *args, check=False)
    assert cli.returncode != 0
    with pytest.raises(stipple.Error) as caught:
        stipple.importance(path, **kwargs)
    assert "stipple: " + str(caught.value) == cli.stderr.strip()


def test_bad_tone():
    with pytest.raises(stipple.Error, match="tone"):
        stipple.importance("any.png", tone="loud")
