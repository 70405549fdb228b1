"""Meshes in and out: construction from arrays, files, shapes, info, and bad input."""

import numpy as np
import pytest

import limitsurf
from conftest import run, run_fails

QUAD = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)


def test_three_ways_to_give_faces_agree():
    a = limitsurf.Mesh(QUAD, [[0, 1, 2, 3]])
    b = limitsurf.Mesh(QUAD, np.array([[0, 1, 2, 3]], dtype=np.int64))
    c = limitsurf.Mesh(QUAD, np.array([0, 1, 2, 3], dtype=np.int64), np.array([4], dtype=np.int64))
    for m in (a, b, c):
        assert m.vertex_count == 4 and m.face_count == 1
        assert m.faces == [[0, 1, 2, 3]]
        assert m.face_sizes.tolist() == [4]
        assert m.face_indices.dtype == np.int64
        np.testing.assert_array_equal(m.vertices, QUAD)
    assert repr(a) == "limitsurf.Mesh(4 vertices, 1 faces)"


def test_mixed_faces_through_sizes():
    cube = limitsurf.shape("prism-5")
    again = limitsurf.Mesh(cube.vertices, cube.face_indices, cube.face_sizes)
    assert again.faces == cube.faces
    assert sorted(set(cube.face_sizes.tolist())) == [4, 5]


@pytest.mark.parametrize(
    "vertices, faces, sizes, message",
    [
        (np.zeros((4, 2)), [[0, 1, 2]], None, "vertices: expected shape (N, 3), got (4, 2)"),
        (np.zeros((4, 3), dtype=np.float32), [[0, 1, 2]], None, "vertices: expected a 2-D float64"),
        ([[0.0, 0, 0]] * 4, [[0, 1, 2]], None, "vertices: expected a 2-D float64"),
        (QUAD, [[0, 1, 4]], None, "faces: index 4 at position 2 is not a vertex (0 to 3)"),
        (QUAD, [[0, -1, 2]], None, "faces: index -1"),
        (QUAD, [[0, 1]], None, "faces: face 0 has 2 corners"),
        (QUAD, "abc", None, "faces: expected a list of index lists"),
        (QUAD, np.array([0, 1, 2, 3]), np.array([3]), "face_sizes: sizes add up to 3"),
        (QUAD, np.array([0, 1, 2, 3]), np.array([2, 2]), "face_sizes: a face of 2 corners"),
        (QUAD, np.array([0.0, 1, 2, 3]), np.array([4]), "faces: expected a 1-D int64"),
    ],
)
def test_bad_arrays_name_the_argument(vertices, faces, sizes, message):
    with pytest.raises(limitsurf.LimitsurfError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        limitsurf.Mesh(vertices, faces, sizes)


def test_errors_are_value_errors():
    assert issubclass(limitsurf.LimitsurfError, ValueError)


def test_write_then_read_keeps_every_bit(tmp_path):
    fan = limitsurf.shape("figure-1")
    for ext in ("obj", "ply", "off"):
        path = tmp_path / f"fan.{ext}"
        fan.write(str(path))
        back = limitsurf.read(str(path))
        assert back.faces == fan.faces
        np.testing.assert_array_equal(back.vertices, fan.vertices)


def test_read_and_write_failures(tmp_path):
    with pytest.raises(OSError):
        limitsurf.read(str(tmp_path / "missing.obj"))
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nf 1 2 3\n")
    with pytest.raises(limitsurf.LimitsurfError, match="bad.obj"):
        limitsurf.read(str(bad))
    with pytest.raises(limitsurf.LimitsurfError):
        limitsurf.shape("cube").write(str(tmp_path / "cube.xyz"))
    with pytest.raises(OSError):
        limitsurf.shape("cube").write(str(tmp_path / "no" / "such" / "dir.obj"))


def test_info_is_info_json(cli, tmp_path):
    import json

    for name in ("cube", "figure-1", "boundary-fan-3", "creased-cube"):
        path = tmp_path / f"{name}.obj"
        run(cli, "shape", name, "-o", str(path))
        assert limitsurf.read(str(path)).info() == json.loads(run(cli, "info", str(path), "--json"))


def test_nan_coordinates_are_refused_with_the_clis_message(cli, tmp_path):
    v = QUAD.copy()
    v[2, 1] = np.nan
    m = limitsurf.Mesh(v, [[0, 1, 2, 3]])
    with pytest.raises(limitsurf.LimitsurfError) as caught:
        m.info()
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3 4\n")
    assert str(caught.value) in run_fails(cli, "info", str(path))


def test_shapes_by_name(cli):
    listed = limitsurf.shape()
    for line in run(cli, "shape", "--list").splitlines():
        name, counts = line.split("\t")
        v, f = counts.replace(" vertices,", "").replace(" faces", "").split()
        assert listed[name] == (int(v), int(f))
    assert limitsurf.shape("pole-9x2").info()["max_valence"] == 9
    with pytest.raises(limitsurf.LimitsurfError, match="unknown shape 'blob'"):
        limitsurf.shape("blob")
    with pytest.raises(limitsurf.LimitsurfError, match="the valence must be 3 to 1024"):
        limitsurf.shape("fan-2x1")


def test_trimesh_round_trip():
    trimesh = pytest.importorskip("trimesh", reason="scripts/test installs trimesh")
    cube = limitsurf.shape("cube")
    t = cube.to_trimesh()
    assert isinstance(t, trimesh.Trimesh) and t.faces.shape == (12, 3)
    back = limitsurf.Mesh.from_trimesh(t)
    np.testing.assert_array_equal(back.vertices, cube.vertices)
    assert back.face_count == 12


def test_pyvista_conversion_or_a_clear_message():
    cube = limitsurf.shape("prism-6")
    try:
        import pyvista
    except ImportError:
        with pytest.raises(ImportError, match="pip install pyvista"):
            cube.to_pyvista()
    else:
        poly = cube.to_pyvista()
        assert isinstance(poly, pyvista.PolyData) and poly.n_cells == cube.face_count


def test_the_vtk_cell_array_keeps_every_polygon():
    # What to_pyvista hands to pyvista.PolyData (tested here without VTK installed).
    from limitsurf import _vtk_cells

    prism = limitsurf.shape("prism-5")
    cells = _vtk_cells(prism).tolist()
    at, faces = 0, []
    while at < len(cells):
        faces.append(cells[at + 1 : at + 1 + cells[at]])
        at += 1 + cells[at]
    assert faces == prism.faces
