"""Scenario.eval on 10^4 points against the linear machines written again
in NumPy (numpy_model.py, no code shared with models/)."""
import numpy as np
import pytest

import dexcube
import numpy_model
from conftest import scenario


@pytest.mark.parametrize("name", ["orthoglide.toml", "uranesx.toml"])
def test_eval_agrees_with_an_independent_numpy_model(name):
    s = dexcube.load(scenario(name))
    rng = np.random.default_rng(22)
    pts = rng.uniform(-0.9, 0.9, size=(10_000, s.dimension))
    e = s.eval(pts)
    ref = numpy_model.evaluate(s.to_dict(), pts, 0.5, 2.0)
    assert np.array_equal(e.in_cylinders, ref["in_cylinders"])
    inside = ref["in_cylinders"]
    assert 1000 < inside.sum() < 10_000  # both sides of the cylinders are exercised
    assert np.allclose(e.clearance, ref["clearance"], rtol=1e-12, atol=1e-12)
    # away from singular configurations (psi_3 huge) the SVD agrees closely
    ok = inside & (ref["kappa"] < 1e3)
    for key in ("psi", "kappa", "joints", "margin_psi_min", "margin_psi_max"):
        assert np.allclose(getattr(e, key)[ok], ref[key][ok], rtol=1e-8, atol=1e-10), key
        assert np.all(np.isnan(getattr(e, key)[~inside])), key
    assert e.psi.shape == (10_000, 3) and e.kappa.shape == (10_000,)
    # dextrous exactly where both margins are >= 0 (points off the boundary)
    clear = ok & (np.minimum(np.abs(ref["margin_psi_min"]), np.abs(ref["margin_psi_max"])) > 1e-9)
    expected = (ref["margin_psi_min"] >= 0) & (ref["margin_psi_max"] >= 0)
    assert np.array_equal(e.dextrous[clear], expected[clear])


def test_certified_verdicts_agree_with_the_margins():
    s = dexcube.load(scenario("orthoglide.toml"))
    pts = np.random.default_rng(5).uniform(-0.8, 0.8, size=(2000, 3))
    e = s.eval(pts, certified=True)
    assert set(np.unique(e.verdict)) <= {-1, 0, 1}
    assert np.all(e.margin[e.verdict == 1] >= 0.0)
    assert np.all(e.margin[e.verdict == -1] < 0.0)
    assert (e.verdict == 1).sum() > 100 and (e.verdict == -1).sum() > 100


def test_eval_threads_give_the_same_numbers():
    s = dexcube.load(scenario("delta.toml"))
    pts = np.random.default_rng(1).uniform([-0.3, -0.3, -1.1], [0.3, 0.3, -0.6], size=(5000, 3))
    one, many = s.eval(pts, threads=1), s.eval(pts, threads=2)
    for key in ("psi", "kappa", "joints", "clearance", "margin"):
        assert np.array_equal(getattr(one, key), getattr(many, key), equal_nan=True), key
    assert one.in_cylinders.any()


def test_joint_limits_margin_is_reported_with_limits():
    s = dexcube.load(scenario("orthoglide.toml"), set={"limits.rho": [[-1.2, -0.7]] * 3})
    e = s.eval(np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]]))
    assert e.margin_joint_limits.shape == (2,)
    assert e.margin_joint_limits[0] == pytest.approx(min(-1.0 + 1.2, -0.7 + 1.0))
    assert not hasattr(dexcube.load(scenario("orthoglide.toml")).eval([[0, 0, 0]]), "margin_joint_limits")
