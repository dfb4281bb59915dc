"""Quantities behind the claims: Eq. 26 (derived and printed), sign boundaries, pad conditions, rates."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.studies.quantities import (
    exponential_rate,
    gamma_functions,
    net_motion,
    pad_solutions,
    printed_drift_averages,
    sign_boundary,
    y_equation_net,
)


@pytest.fixture(scope="module")
def gam(der2, paper_cfg):
    return gamma_functions(der2, paper_cfg)


def test_gamma_d_derived_and_printed_are_mu_nu_swapped(gam, paper_cfg):
    phi = np.linspace(-3, 3, 61)
    mu, nu, M = paper_cfg["mu"], paper_cfg["nu"], paper_cfg["mass"]
    c2, s2 = np.cos(phi) ** 2, np.sin(phi) ** 2
    # closed forms of Eq. 26; 1e-12: rounding of the lambdified expressions
    assert_allclose(gam["derived"][0](phi), (nu * c2 + mu * s2) / M, atol=1e-12)
    assert_allclose(gam["printed"][0](phi), (mu * c2 + nu * s2) / M, atol=1e-12)


def test_y_equation_reproduces_the_full_simulation(gam, model2, paper_cfg):
    """With d1 = -d2 the y equation of Eq. 16 is Eq. 26 exactly: the 1-D ODE gives the full run's y Delta."""
    from paperrepro.dynamics.simulation import Integrator, simulate
    from paperrepro.setup import y_gait_from, y_gait_robot

    g = y_gait_from(paper_cfg)
    full = net_motion(simulate(model2, g, y_gait_robot(paper_cfg), integrator=Integrator(rtol=1e-10, atol=1e-12)))
    # 1e-7: two integrations at rtol 1e-10 of a 0.4 m motion
    assert y_equation_net(g, *gam["derived"]) == pytest.approx(full["y"], abs=1e-7)


def test_sign_boundary():
    assert sign_boundary(np.cos, np.pi) == pytest.approx(np.pi / 2, abs=2e-4)
    assert np.isnan(sign_boundary(lambda p: 1 + 0 * p, np.pi))
    assert sign_boundary(lambda p: p - 1.0, 2.0) == pytest.approx(1.0, abs=2e-4)


def test_pad_conditions(der2):
    y = pad_solutions(der2, [("x", "push_dphi1"), ("theta", "drift_y"), ("theta", "push_dphi1")])
    assert [{str(k): str(v) for k, v in s.items()} for s in y] == [{"d1": "-d2"}]
    x = pad_solutions(der2, [("y", "drift_x"), ("y", "push_dphi1"), ("theta", "drift_x"), ("theta", "push_dphi1")])
    assert x == []


def test_exponential_rate():
    t = np.linspace(0, 10, 1001)
    assert exponential_rate(t, 3 * np.exp(-0.7 * t)) == pytest.approx(0.7, rel=1e-9)
    assert np.isnan(exponential_rate(t, 0 * t))


def test_printed_drift_diagonal_x_y(paper_cfg):
    """Printed A_D: x ((nu - mu) s^2 - nu)/M and y ((mu - nu) s^2 - mu)/M average to -(mu + nu)/2M."""
    avg = printed_drift_averages(paper_cfg)
    want = -(paper_cfg["mu"] + paper_cfg["nu"]) / (2 * paper_cfg["mass"])
    assert avg["x"] == pytest.approx(want, abs=1e-12) and avg["y"] == pytest.approx(want, abs=1e-12)


def test_net_motion_and_locked_sections():
    import pandas as pd

    from paperrepro.dynamics.gaits import y_gait
    from paperrepro.studies.quantities import locked_rest_ratios, locked_sections

    t = np.linspace(0, 10, 1001)
    df = pd.DataFrame({"t": t, "x": 0 * t, "y": -0.5 * t / 10, "theta": 0.2 * t / 10})
    assert net_motion(df) == pytest.approx({"x": 0.0, "y": -0.5, "theta": 0.2}, abs=1e-12)
    assert net_motion(df, 0, 5)["y"] == pytest.approx(-0.25, abs=1e-12)
    assert locked_sections(y_gait()) == [(5.0, 15.0), (20.0, 30.0)]
    df = df.assign(dx=np.exp(-t), dy=0 * t, dtheta=0 * t)
    assert_allclose(locked_rest_ratios(df, [(0.0, 5.0)]).ratio.iloc[0], np.exp(-5), rtol=1e-9)
