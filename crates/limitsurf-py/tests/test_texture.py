"""Texture coordinates from Python: the command line's numbers, bit for bit."""

import numpy as np
import pytest

import limitsurf
from conftest import run, run_fails

# A 2 x 2 grid whose UVs split into two islands along its middle column of edges.
SEAM_OBJ = """\
v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0.3\nv 2 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0
vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.5 0.5\nvt 0.6 0\nvt 1 0\nvt 0.6 0.5\nvt 1 0.5
vt 0 1\nvt 0.5 1\nvt 0.6 1\nvt 1 1
f 1/1 2/2 5/4 4/3\nf 2/5 3/6 6/8 5/7\nf 4/3 5/4 8/10 7/9\nf 5/7 6/8 9/12 8/11
"""


@pytest.fixture
def seam(tmp_path):
    path = tmp_path / "seam.obj"
    path.write_text(SEAM_OBJ)
    return path


def corner_values(mesh):
    return mesh.uvs[mesh.uv_indices]


def test_read_and_build_texture_coordinates(seam):
    mesh = limitsurf.read(str(seam))
    assert mesh.uvs.shape == (12, 2)
    assert mesh.uv_indices.shape == (16,)
    again = limitsurf.Mesh(
        mesh.vertices, mesh.face_indices, face_sizes=mesh.face_sizes, uvs=mesh.uvs,
        uv_indices=mesh.uv_indices,
    )
    np.testing.assert_array_equal(corner_values(again), corner_values(mesh))
    per_vertex = limitsurf.Mesh(mesh.vertices, mesh.faces, uvs=mesh.vertices[:, :2].copy())
    np.testing.assert_array_equal(per_vertex.uv_indices, per_vertex.face_indices)
    assert limitsurf.Mesh(mesh.vertices, mesh.faces).uvs is None


@pytest.mark.parametrize("fvar", ["none", "corners-only", "corners-plus1", "boundaries", "all"])
@pytest.mark.parametrize("limit", [False, True])
def test_refine_equals_the_cli(cli, tmp_path, seam, fvar, limit):
    out = tmp_path / "out.obj"
    run(cli, "refine", str(seam), "-n", "2", "--fvar", fvar, *(["--limit"] if limit else []),
        "-o", str(out))
    theirs = limitsurf.read(str(out))
    ours = limitsurf.read(str(seam)).refine(2, fvar=fvar, limit=limit)
    np.testing.assert_array_equal(corner_values(ours), corner_values(theirs))


def test_tessellate_carries_texture_coordinates(cli, tmp_path, seam):
    out = tmp_path / "t.obj"
    run(cli, "tessellate", str(seam), "--method", "exact", "-n", "2", "--fvar", "none",
        "-o", str(out))
    theirs = limitsurf.read(str(out))
    ours = limitsurf.tessellate(limitsurf.read(str(seam)), "exact", levels=2, fvar="none")
    assert ours["uvs"].shape == (ours["vertices"].shape[0], 2)
    # The OBJ holds one vt per vertex, in vertex order.
    np.testing.assert_array_equal(ours["uvs"], theirs.uvs)
    plain = limitsurf.tessellate(limitsurf.shape("cube"), "exact", levels=2)
    assert "uvs" not in plain


def test_bad_texture_coordinates_are_named(cli, seam):
    mesh = limitsurf.read(str(seam))
    with pytest.raises(limitsurf.LimitsurfError, match="uv_indices"):
        limitsurf.Mesh(mesh.vertices, mesh.faces, uvs=mesh.uvs, uv_indices=np.zeros(3, np.int64))
    with pytest.raises(limitsurf.LimitsurfError, match="uv_indices"):
        limitsurf.Mesh(mesh.vertices, mesh.faces, uvs=mesh.uvs,
                       uv_indices=np.full(16, 99, np.int64))
    with pytest.raises(limitsurf.LimitsurfError, match="one per vertex"):
        limitsurf.Mesh(mesh.vertices, mesh.faces, uvs=mesh.uvs)
    with pytest.raises(limitsurf.LimitsurfError, match=r"shape \(N, 2\)"):
        limitsurf.Mesh(mesh.vertices, mesh.faces, uvs=mesh.vertices)
    with pytest.raises(limitsurf.LimitsurfError, match="corners-plus1"):
        mesh.refine(1, fvar="linear")
    run_fails(cli, "refine", "x.obj", "-n", "1", "--fvar", "linear", "-o", "y.obj")
