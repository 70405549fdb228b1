"""Pictures from Python: `limitsurf render`'s images as arrays, and its PNG bytes."""

import numpy as np
import pytest

import limitsurf
from conftest import run


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        (dict(), []),
        (dict(method="exact", levels=2, color="deviation", edges=True),
         ["--method", "exact", "-n", "2", "--color", "deviation", "--edges"]),
        (dict(method="limit", levels=2, view="close-up", shading="flat"),
         ["--method", "limit", "-n", "2", "--view", "close-up", "--shading", "flat"]),
    ],
)
def test_render_equals_the_cli(cli, tmp_path, kwargs, flags):
    cage_path = tmp_path / "cage.obj"
    run(cli, "shape", "figure-1", "-o", str(cage_path))
    theirs = tmp_path / "theirs.png"
    ours = tmp_path / "ours.png"
    size = ["--width", "160", "--height", "120", "--supersample", "1"]
    run(cli, "render", str(cage_path), "--scheme", "bounded:lambda=0.9", *flags, *size, "-o", str(theirs))
    image = limitsurf.render(
        limitsurf.read(str(cage_path)), scheme="bounded:lambda=0.9", width=160, height=120,
        supersample=1, output=str(ours), **kwargs,
    )
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10, "a picture, not a blank"
    assert ours.read_bytes() == theirs.read_bytes()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(view="sideways"), "--view: unknown view"),
        (dict(color="deviation"), "a colour map needs --method"),
        (dict(method="limit", color="heat"), "unknown colour map"),
        (dict(shading="glossy"), "shading: unknown shading 'glossy'"),
        (dict(method="fast"), "method: unknown method 'fast'"),
        (dict(width=0), "render"),
    ],
)
def test_bad_pictures(kwargs, message):
    with pytest.raises(limitsurf.LimitsurfError, match=message):
        limitsurf.render(limitsurf.shape("cube"), **kwargs)


def test_a_failed_render_keeps_the_old_file(tmp_path):
    out = tmp_path / "picture.png"
    out.write_bytes(b"old")
    with pytest.raises(limitsurf.LimitsurfError):
        limitsurf.render(limitsurf.shape("cube"), view="sideways", output=str(out))
    assert out.read_bytes() == b"old"
