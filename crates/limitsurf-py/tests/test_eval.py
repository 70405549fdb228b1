"""Exact evaluation from Python: the command line's numbers, vectorised, checked input."""

import threading

import numpy as np
import pytest

import limitsurf
from conftest import run


def points(mesh, count=300, seed=7):
    rng = np.random.default_rng(seed)
    face = rng.integers(0, mesh.face_count, count).astype(np.int64)
    sizes = mesh.face_sizes[face]
    u = rng.random(count) ** 6  # many points near a corner, some deep
    v = rng.random(count) ** 6
    # n-gon faces: the first quad sub-face (half the unit square).
    u = np.where(sizes == 4, u, 0.5 * u)
    v = np.where(sizes == 4, v, 0.5 * v)
    return face, u, v


# bounded-2ring designs its rules per valence, which an unoptimised build takes tens of
# seconds for at valences 3 and 8: it is compared on the boundary fan alone.
@pytest.mark.parametrize(
    "shape, scheme",
    [(s, c) for s in ("figure-1", "prism-6", "boundary-fan-3") for c in ("catmull-clark", "bounded:lambda=0.9")]
    + [("boundary-fan-3", "bounded-2ring:lambda=0.9")],
)
def test_evaluate_equals_the_cli_bit_for_bit(cli, tmp_path, shape, scheme):
    cage_path = tmp_path / "cage.obj"
    run(cli, "shape", shape, "-o", str(cage_path))
    cage = limitsurf.read(str(cage_path))
    face, u, v = points(cage)
    pts = tmp_path / "points.txt"
    pts.write_text("".join(f"{int(f)} {float(a)!r} {float(b)!r}\n" for f, a, b in zip(face, u, v)))
    text = run(cli, "eval", str(cage_path), "-p", str(pts), "--scheme", scheme, "--normals")
    theirs = np.array([[float(x) for x in line.split()] for line in text.splitlines()])
    ours = limitsurf.Evaluator(cage, scheme).evaluate(face, u, v)
    got = np.hstack([ours["position"], ours["du"], ours["dv"], ours["normal"]])
    np.testing.assert_array_equal(got, theirs)


def test_second_derivatives_on_request():
    ev = limitsurf.Evaluator(limitsurf.shape("figure-1"), "bounded:lambda=0.9")
    face, u, v = points(limitsurf.shape("figure-1"), 50)
    first = ev.evaluate(face, u, v)
    both = ev.evaluate(face, u, v, derivatives=2)
    assert "duu" not in first
    for k in ("position", "du", "dv", "normal", "depth"):
        np.testing.assert_array_equal(first[k], both[k])
    assert np.isfinite(both["duu"]).all() and both["dvv"].shape == (50, 3)
    # Curvatures from the fundamental forms, as LimitSample::curvatures computes them.
    du, dv, n = both["du"], both["dv"], both["normal"]
    E, F, G = (du * du).sum(1), (du * dv).sum(1), (dv * dv).sum(1)
    L, M, N = (both["duu"] * n).sum(1), (both["duv"] * n).sum(1), (both["dvv"] * n).sum(1)
    K = (L * N - M * M) / (E * G - F * F)
    np.testing.assert_allclose(both["gaussian_curvature"], K, rtol=1e-9, atol=1e-9)
    # A point at the EV itself.
    at = ev.evaluate(0, 0.0, 0.0, derivatives=2)
    assert at["position"].shape == (1, 3) and at["at_irregular_vertex"][0]
    assert np.isnan(at["gaussian_curvature"][0])


def test_scalars_and_depths():
    cage = limitsurf.shape("fan-8x4")
    ev = limitsurf.Evaluator(cage)
    out = ev.evaluate(0, 1e-30, 1e-30)
    assert out["depth"][0] > 90 and not out["at_irregular_vertex"][0]
    assert ev.face_count == cage.face_count and ev.irregular_vertex_count >= 1


@pytest.mark.parametrize(
    "args, message",
    [
        ((np.array([0.0]), np.array([0.5]), np.array([0.5])), "face: expected a 1-D int64"),
        ((np.array([0]), np.array([0.5, 0.1]), np.array([0.5])), "same length, got 1, 2 and 1"),
        ((np.array([-1]), np.array([0.5]), np.array([0.5])), "face: point 0: face -1 is negative"),
        ((np.array([0, 99]), np.array([0.5, 0.5]), np.array([0.5, 0.5])), r"point: 1 \(face 99"),
        ((np.array([0]), np.array([1.5]), np.array([0.5])), r"point: 0 .*outside \[0, 1\]"),
        ((np.array([0]), np.array([np.nan]), np.array([0.5])), "point: 0"),
    ],
)
def test_bad_points_name_the_point(args, message):
    ev = limitsurf.Evaluator(limitsurf.shape("cube"))
    with pytest.raises(limitsurf.LimitsurfError, match=message):
        ev.evaluate(*args)


def test_bad_derivatives():
    with pytest.raises(limitsurf.LimitsurfError, match="derivatives: 3: expected 1 or 2"):
        limitsurf.Evaluator(limitsurf.shape("cube")).evaluate(0, 0.5, 0.5, derivatives=3)


def test_threads_evaluate_at_once_with_the_same_results():
    cage = limitsurf.shape("figure-1")
    ev = limitsurf.Evaluator(cage, "bounded:lambda=0.9")
    face, u, v = points(cage, 2000)
    expected = ev.evaluate(face, u, v)["position"]
    results = []

    def work():
        results.append(ev.evaluate(face, u, v)["position"])

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4
    for r in results:
        np.testing.assert_array_equal(r, expected)
