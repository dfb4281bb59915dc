"""Eq. (17), (18), Definition 4 and the paper's gaits: values, derivatives, structure."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_step_derivatives_match_finite_differences(kind):
    st = gaits.sigmoid_step(1.0, 6.0, 0.2, 1.3, s=3.0, kind=kind)
    t = np.linspace(1.05, 5.95, 200)
    h = 1e-5
    f, df, ddf = st(t)
    fp, fm = st(t + h)[0], st(t - h)[0]
    # central differences, O(h^2) truncation and O(eps/h) rounding: measured 8.1e-11 and 1.9e-10
    assert_allclose(df, (fp - fm) / (2 * h), atol=1e-9)
    dfp, dfm = st(t + h)[1], st(t - h)[1]
    assert_allclose(ddf, (dfp - dfm) / (2 * h), atol=2e-9)


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_step_limits_and_monotone(kind):
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind=kind)
    f, df, _ = st(np.array([-1.0, 0.0, 5.0, 7.0]))
    assert_allclose(f, [0.0, 0.0, 1.0, 1.0])
    assert_allclose(df, 0.0)
    inside = st(np.linspace(0.01, 4.99, 500))[1]
    assert np.all(inside > 0)


def test_quintic_is_c2_at_both_ends():
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, kind="quintic")
    eps = 1e-7
    for t in (eps, 5 - eps):
        f, df, ddf = st(np.array([t]))
        # exact values there: 30 u^2/h = 2.4e-15 and 60 u/h^2 = 4.8e-8 (u = eps/h), vanishing with eps
        assert abs(df[0]) < 3e-15 and abs(ddf[0]) < 5e-8


def test_logistic_jump_is_the_documented_size():
    # s (b - a)/2 = 12.5 -> f(a+) - A = (B - A)/(1 + e^12.5)
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind="logistic")
    jump = st(np.array([1e-12]))[0][0]
    assert_allclose(jump, 1 / (1 + np.exp(12.5)), rtol=1e-10)  # measured 8.5e-12 (the 1e-12 s offset)
    normalised = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind="logistic_normalised")
    assert abs(normalised(np.array([1e-12]))[0][0]) < 1e-15  # measured 3e-17: continuous


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_scalar_path_equals_vectorised(kind):
    g = gaits.x_gait(kind=kind)
    t = np.linspace(0, 120, 997)
    vec = np.array(g(t))
    scal = np.array([g.at(tt) for tt in t]).T
    assert_allclose(scal, vec, atol=3e-14)  # math.tanh vs np.tanh rounding: measured 2.8e-15


def test_eq18_segment_is_cyclic_and_piecewise():
    g = gaits.y_gait()
    phi, dphi, _ = g(np.array([0.0, 5.0, 10.0, 15.0, 20.0, 30.0]))
    # breakpoints and locked sections: the pieces' constants exactly (measured 0)
    assert_allclose(phi, [0, 1, 1, 1, 0, 0], atol=1e-15)
    assert_allclose(dphi, 0.0, atol=1e-15)
    assert_allclose(g.breaks, [0, 5, 15, 20, 30])


def test_x_gait_sign_sequence_and_mirror():
    g = gaits.x_gait()
    mids = np.array([10.0, 40.0, 70.0, 100.0])  # locked sections of the four segments
    assert_allclose(g(mids)[0], [1, -1, -1, 1], atol=1e-15)  # locked: exact (measured 0)
    assert_allclose(g(np.array([0.0, 30.0, 60.0, 90.0, 120.0]))[0], 0.0, atol=1e-15)


def test_reverse_is_definition_4():
    g = gaits.fig3_input()
    r = gaits.reverse(g)
    t = np.linspace(0, 15, 301)
    for a, b in zip(g(t), r(t)):
        assert_allclose(b, -a, atol=0)
    assert r.duration == g.duration


def test_bad_parameters_raise():
    with pytest.raises(ValueError, match="a < b"):
        gaits.sigmoid_step(5.0, 5.0, 0, 1)
    with pytest.raises(ValueError, match="kappa > b"):
        gaits.gait_segment(0, 5, 0, 1, 5, 5)
    with pytest.raises(ValueError, match="s must be > 0"):
        gaits.sigmoid_step(0, 5, 0, 1, s=0.0)
    with pytest.raises(ValueError, match="sigmoid must be one of"):
        gaits.sigmoid_step(0, 5, 0, 1, kind="tanh")
    with pytest.raises(ValueError, match="period >= kappa"):
        gaits.x_gait(period=10.0)
