"""Scheme analysis from Python: `scheme analyze --json`, with arrays."""

import json

import numpy as np
import pytest

import limitsurf
from conftest import run


@pytest.mark.parametrize("scheme, valence", [("catmull-clark", 5), ("bounded:lambda=0.9", 8), ("bounded-2ring:lambda=0.8", 3)])
def test_analyze_equals_the_cli(cli, scheme, valence):
    theirs = json.loads(run(cli, "scheme", "analyze", "--valence", str(valence), "--scheme", scheme, "--json"))
    ours = limitsurf.Scheme(scheme).analyze(valence)
    assert ours["eigenvalues"].dtype == np.complex128
    np.testing.assert_array_equal(ours["eigenvalues"].real, [z["re"] for z in theirs["eigenvalues"]])
    np.testing.assert_array_equal(ours["eigenvalues"].imag, [z["im"] for z in theirs["eigenvalues"]])
    np.testing.assert_array_equal(ours["limit_stencil"]["edge"], theirs["limit_stencil"]["edge"])
    for key in ("eigenvalues", "limit_stencil", "tangent_stencils"):
        ours.pop(key)
        theirs.pop(key)
    assert ours == theirs


def test_catmull_clark_at_valence_five_has_its_textbook_lambda():
    a = limitsurf.Scheme("cc").analyze(5)
    # Catmull-Clark's subdominant eigenvalue at valence n: (5 + cos(2π/n) + cos(π/n)·√(18 + 2cos(2π/n)))/16.
    c = np.cos(2 * np.pi / 5)
    expected = (5 + c + np.cos(np.pi / 5) * np.sqrt(18 + 2 * c)) / 16
    assert abs(a["lambda"] - expected) < 1e-12
    assert a["characteristic_map"]["injective"] and a["reach"] == "one-ring"


def test_bad_analysis_requests():
    with pytest.raises(limitsurf.LimitsurfError, match="valence 2 is out of range"):
        limitsurf.Scheme("cc").analyze(2)
    with pytest.raises(limitsurf.LimitsurfError, match="reach: unknown reach 'three-ring'"):
        limitsurf.Scheme("cc").analyze(5, reach="three-ring")


def test_tune_equals_scheme_tune_json(cli):
    theirs = json.loads(run(cli, "scheme", "tune", "--valences", "3,5", "--json"))
    assert limitsurf.tune([3, 5]) == theirs
    assert limitsurf.tune("3,5") == theirs


def test_tune_the_two_ring_rules_at_a_fixed_lambda(cli):
    args = ["scheme", "tune", "--valences", "5", "--two-ring", "--lambda", "0.8", "--evaluations", "12", "--json"]
    theirs = json.loads(run(cli, *args))
    assert limitsurf.tune([5], two_ring=True, lambda_=0.8, evaluations=12) == theirs


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(valences=[2]), "--valences: '2' is not a valence range"),
        (dict(valences="3-99"), "each 3 to 64"),
        (dict(valences=3.5), "valences: expected a list of valences"),
        (dict(valences=[5], family="loop"), "family: unknown family 'loop'"),
        (dict(valences=[5], two_ring=True), "lambda_: two_ring needs lambda_"),
    ],
)
def test_bad_tune_requests(kwargs, message):
    with pytest.raises(limitsurf.LimitsurfError, match=message):
        limitsurf.tune(**kwargs)
