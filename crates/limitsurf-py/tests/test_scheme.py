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
