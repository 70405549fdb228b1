"""Refinement from Python gives the command line's numbers, bit for bit."""

import numpy as np
import pytest

import limitsurf
from conftest import run


@pytest.mark.parametrize(
    "shape, args",
    [
        ("figure-1", ["--scheme", "catmull-clark"]),
        ("figure-1", ["--scheme", "bounded:lambda=0.9"]),
        ("boundary-fan-3", ["--boundary", "edge-and-corner"]),
        ("creased-cube", []),
        ("prism-5", ["--limit"]),
        ("cube", ["--scheme", "bounded", "--limit"]),
    ],
)
def test_refine_equals_the_cli(cli, tmp_path, shape, args):
    cage = tmp_path / "cage.obj"
    out = tmp_path / "out.obj"
    run(cli, "shape", shape, "-o", str(cage))
    run(cli, "refine", str(cage), "-n", "2", *args, "-o", str(out))
    theirs = limitsurf.read(str(out))
    opts = dict(zip(args[::2], args[1::2])) if "--limit" not in args else {}
    scheme = opts.get("--scheme", "catmull-clark")
    if "--limit" in args:
        scheme = args[args.index("--scheme") + 1] if "--scheme" in args else "catmull-clark"
    ours = limitsurf.read(str(cage)).refine(
        2,
        scheme=scheme,
        boundary=opts.get("--boundary"),
        limit="--limit" in args,
    )
    assert ours.faces == theirs.faces
    np.testing.assert_array_equal(ours.vertices, theirs.vertices)
    if "--limit" in args:
        assert ours.normals is not None
        np.testing.assert_allclose(np.linalg.norm(ours.normals, axis=1), 1.0, atol=1e-12)


def test_a_scheme_object_and_its_name_are_the_same():
    cage = limitsurf.shape("fan-5x3")
    s = limitsurf.Scheme("bounded:lambda=0.85")
    assert s.name == "bounded:lambda=0.85" and repr(s) == 'limitsurf.Scheme("bounded:lambda=0.85")'
    a = cage.refine(1, scheme=s)
    b = cage.refine(1, scheme="bounded:lambda=0.85")
    np.testing.assert_array_equal(a.vertices, b.vertices)


def test_a_non_manifold_cage_is_refined_as_opensubdiv_does():
    # Two quads sharing a vertex only (a bow tie): its manifold copy is refined.
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 1, 0], [2, 2, 0], [1, 2, 0]], dtype=float)
    m = limitsurf.Mesh(v, [[0, 1, 2, 3], [2, 4, 5, 6]])
    assert m.refine(1).face_count == 8


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(scheme="loop"), "--scheme: unknown scheme 'loop'"),
        (dict(scheme=3), "scheme: expected a limitsurf.Scheme or a scheme name"),
        (dict(boundary="sideways"), "--boundary: unknown boundary rule 'sideways'"),
        (dict(crease_method="fast"), "--crease-method: unknown value 'fast'"),
        (dict(scheme="bounded:lambda=1.5"), "lambda"),
    ],
)
def test_bad_rules_raise_the_clis_message(kwargs, message):
    with pytest.raises(limitsurf.LimitsurfError, match=message):
        limitsurf.shape("cube").refine(1, **kwargs)


def test_absurd_levels_are_refused_not_attempted():
    with pytest.raises(limitsurf.LimitsurfError):
        limitsurf.shape("cube").refine(40)


def test_a_plan_re_applies_to_new_positions_and_any_width():
    cage = limitsurf.shape("figure-1")
    plan = limitsurf.RefinementPlan(cage, 2, scheme="bounded:lambda=0.9")
    fine = cage.refine(2, scheme="bounded:lambda=0.9")
    assert plan.levels == 2 and plan.vertex_count == fine.vertex_count
    np.testing.assert_array_equal(plan.apply(cage.vertices), fine.vertices)
    # Animation: moved positions give the refinement of the moved cage.
    moved = cage.vertices * [1.0, 2.0, 0.5] + [0.0, 0.0, 1.0]
    again = limitsurf.Mesh(moved, cage.faces).refine(2, scheme="bounded:lambda=0.9")
    np.testing.assert_array_equal(plan.apply(moved), again.vertices)
    assert plan.mesh(moved).faces == again.faces
    # Primvars of any width: each column on its own.
    data = np.column_stack([cage.vertices, cage.vertices[:, :2] ** 2])
    out = plan.apply(data)
    assert out.shape == (fine.vertex_count, 5)
    np.testing.assert_array_equal(out[:, :3], fine.vertices)
    np.testing.assert_array_equal(out[:, 3:4], plan.apply(np.ascontiguousarray(data[:, 3:4])))
    # A constant stays constant (the rules are affine).
    np.testing.assert_allclose(plan.apply(np.ones((cage.vertex_count, 1))), 1.0, atol=1e-14)


def test_a_plan_checks_its_input():
    cage = limitsurf.shape("cube")
    plan = limitsurf.RefinementPlan(cage, 1)
    with pytest.raises(limitsurf.LimitsurfError, match=r"values: expected shape \(8, k\)"):
        plan.apply(np.zeros((7, 3)))
    with pytest.raises(limitsurf.LimitsurfError, match="values: expected a 2-D float64"):
        plan.apply(np.zeros(8))
