"""Polygonizations from Python: the command line's triangles, with provenance."""

import numpy as np
import pytest

import limitsurf
from conftest import run


def test_the_six_methods():
    assert limitsurf.methods() == ["uniform", "limit", "adaptive", "bezier-spokes", "exact", "bezier-triangles"]


@pytest.mark.parametrize("method", ["uniform", "limit", "adaptive", "bezier-spokes", "exact", "bezier-triangles"])
def test_tessellate_equals_the_cli(cli, tmp_path, method):
    cage_path = tmp_path / "cage.obj"
    run(cli, "shape", "figure-1", "-o", str(cage_path))
    out = tmp_path / "out.ply"
    prov = tmp_path / "prov.txt"
    run(cli, "tessellate", str(cage_path), "-m", method, "-n", "3", "--scheme", "bounded:lambda=0.9",
        "-o", str(out), "--provenance", str(prov))
    theirs = limitsurf.read(str(out))
    ours = limitsurf.tessellate(limitsurf.read(str(cage_path)), method, levels=3, scheme="bounded:lambda=0.9")
    np.testing.assert_array_equal(ours["vertices"], theirs.vertices)
    np.testing.assert_array_equal(ours["normals"], theirs.normals)
    np.testing.assert_array_equal(ours["triangles"], np.array(theirs.faces))
    rows = np.array([[float(x) for x in line.split()] for line in prov.read_text().splitlines() if not line.startswith("#")])
    np.testing.assert_array_equal(ours["face"], rows[:, 0].astype(np.int64))
    np.testing.assert_array_equal(ours["u"], rows[:, 1])
    np.testing.assert_array_equal(ours["v"], rows[:, 2])


def test_provenance_evaluates_to_the_vertices():
    cage = limitsurf.shape("figure-1")
    t = limitsurf.tessellate(cage, "limit", levels=2, scheme="bounded:lambda=0.9")
    ev = limitsurf.Evaluator(cage, "bounded:lambda=0.9")
    at = ev.evaluate(t["face"], t["u"], t["v"])
    np.testing.assert_allclose(at["position"], t["vertices"], atol=1e-12)
    assert t["triangles"].dtype == np.int64 and t["triangles"].max() < len(t["vertices"])


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(method="smooth"), "method: unknown method 'smooth'; expected one of uniform"),
        (dict(method="exact", levels=0), "levels"),
        (dict(method="limit", levels=40), "at most 12 uniform levels"),
        (dict(method="exact", ring_density=99), "ring"),
    ],
)
def test_bad_requests(kwargs, message):
    with pytest.raises(limitsurf.LimitsurfError, match=message):
        limitsurf.tessellate(limitsurf.shape("figure-1"), **kwargs)


def test_compare_equals_compare_json(cli, tmp_path):
    import json

    cage_path = tmp_path / "cage.obj"
    run(cli, "shape", "figure-1", "-o", str(cage_path))
    theirs = json.loads(run(cli, "compare", str(cage_path), "-n", "2", "--scheme", "bounded:lambda=0.9", "--json"))
    ours = limitsurf.compare(limitsurf.read(str(cage_path)), levels=2, scheme="bounded:lambda=0.9")
    assert ours["scheme"] == theirs["scheme"] and ours["levels"] == theirs["levels"]
    assert ours["refused"] == theirs["refused"]
    assert [m["method"] for m in ours["methods"]] == limitsurf.methods()
    for a, b in zip(ours["methods"], theirs["methods"]):
        a.pop("seconds")
        b.pop("seconds")
        assert a == b


def test_compare_some_methods_and_refusals():
    out = limitsurf.compare(limitsurf.shape("cube"), levels=1, methods=["limit", "adaptive"])
    named = [m["method"] for m in out["methods"]] + [r["method"] for r in out["refused"]]
    assert sorted(named) == ["adaptive", "limit"]
    with pytest.raises(limitsurf.LimitsurfError, match="unknown method 'fast'"):
        limitsurf.compare(limitsurf.shape("cube"), methods=["fast"])
