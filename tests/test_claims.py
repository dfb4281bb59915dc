"""Analysis: parity, Table 1 logic, claims from synthetic simulations."""

import numpy as np
import pandas as pd
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from paperrepro.dynamics.gaits import y_gait
from paperrepro.studies.claims import CLAIM_COLUMNS, claims_table
from paperrepro.studies.quantities import locked_rest_ratios, locked_sections, net_motion
from paperrepro.studies.symmetry import parity, prop1_residuals, symmetry_table, symmetry_with_residuals, valid_choices


def test_parity():
    phi = sp.Symbol("phi1", real=True)
    assert parity(sp.cos(phi) * sp.sin(phi) ** 2, phi) == 1
    assert parity(sp.sin(phi) / (2 + sp.cos(2 * phi)), phi) == -1
    assert parity(sp.sin(phi) + sp.cos(phi), phi) is None
    assert parity(sp.sin(phi) ** 2 + sp.cos(phi) ** 2 - 1, phi) == 0


@pytest.fixture(scope="module")
def sym(der2):
    return symmetry_table(der2)


def test_table1_unique_choice_for_general_pads(sym):
    assert valid_choices(sym, "general") == ["(+1, -1, -1)"]
    # 8 choices x 3 pad cases, each with 3 equations x 7 terms
    assert len(sym) == 8 * 3 * 21


def test_wrong_y_sign_fails_on_the_even_y_drift_theta(sym):
    """y drift_theta ~ cos(phi)(d1 + d2) is even: with xi_theta odd it forces xi_y odd."""
    g = sym[(sym.pads == "general") & (sym.choice == "(+1, +1, -1)")]
    bad = g[~g.consistent.astype(bool)]
    assert ("y", "drift_theta") in set(zip(bad.equation, bad.term))
    assert g[(g.equation == "y") & (g.term == "drift_theta")].coefficient_parity.iloc[0] == 1


def test_symmetric_pads_leave_x_theta_sign_free(sym):
    # d1 = -d2: x and theta are identically zero, so (-1, -1, +1) is consistent too
    assert valid_choices(sym, "d1=-d2") == ["(+1, -1, -1)", "(-1, -1, +1)"]


def _synthetic(duration, y_end, theta_end=0.0, x_end=0.0, dt=0.01):
    t = np.round(np.arange(int(round(duration / dt)) + 1) * dt, 10)
    ramp = np.clip(t / duration * 2, 0, 1)
    df = pd.DataFrame({"t": t, "x": x_end * ramp, "y": y_end * ramp, "theta": theta_end * ramp})
    for c in ("dx", "dy", "dtheta"):
        df[c] = np.gradient(df[c[1:]], t)
    return df


def test_net_motion_and_residuals():
    df = _synthetic(30, -0.5, 0.2)
    net = net_motion(df)
    assert_allclose([net["x"], net["y"], net["theta"]], [0, -0.5, 0.2], atol=1e-12)
    rev = df.assign(y=-df.y, theta=-df.theta)
    res = prop1_residuals(df, rev)
    assert res["max|x(r) - x(r_bar)|"] == 0 and res["max|y(r) + y(r_bar)|"] == 0
    bad = df.assign(y=df.y + 1e-3)
    assert prop1_residuals(bad, rev)["max|y(r) + y(r_bar)|"] == pytest.approx(1e-3)


def test_locked_sections_and_rest_ratio():
    assert locked_sections(y_gait()) == [(5.0, 15.0), (20.0, 30.0)]
    t = np.linspace(0, 10, 1001)
    df = pd.DataFrame({"t": t, "dx": np.exp(-t), "dy": 0 * t, "dtheta": 0 * t})
    r = locked_rest_ratios(df, [(0.0, 5.0)])
    assert_allclose(r.ratio.iloc[0], np.exp(-5), rtol=1e-9)


def test_claims_from_synthetic_simulations(der2, model2, paper_cfg):
    """Claims computed from made-up simulations: the statuses follow the numbers, not the paper."""
    sym = symmetry_table(der2)
    fwd = _synthetic(15, 0.2, 0.1, 0.05)
    rev = fwd.assign(y=-fwd.y, theta=-fwd.theta)
    sym = symmetry_with_residuals(sym, prop1_residuals(fwd, rev))
    y_ok = _synthetic(30, 0.372)  # exactly the paper's value
    x_off = _synthetic(120, 0.01, 0.0, -0.5)  # wrong x, residual y
    sims = {"y_gait": y_ok.assign(phi=0.0, dphi=0.1), "x_gait": x_off.assign(phi=0.0, dphi=0.1)}
    claims = claims_table(dict(der=der2, model=model2, cfg=paper_cfg, sims=sims, symmetry=sym)).set_index("claim_id")
    assert list(claims.reset_index().columns) == CLAIM_COLUMNS
    assert claims.loc["y_gait_net_y", "status"] == "reproduced"
    assert claims.loc["x_gait_net_x", "status"] == "not_reproduced"
    assert claims.loc["x_gait_net_x", "abs_error"] == pytest.approx(0.048)
    assert claims.loc["x_gait_net_y", "status"] == "not_reproduced"
    assert claims.loc["prop1_y_odd", "status"] == "reproduced"
    assert claims.loc["table1_unique_choice", "status"] == "reproduced"
    assert set(claims.status) <= {"reproduced", "not_reproduced", "qualitative"}


def test_changed_parameters_make_claims_qualitative(der2, model2, paper_cfg):
    sym = symmetry_table(der2)
    fwd = _synthetic(15, 0.2, 0.1, 0.05)
    sym = symmetry_with_residuals(sym, prop1_residuals(fwd, fwd.assign(y=-fwd.y, theta=-fwd.theta)))
    sims = {
        "y_gait": _synthetic(30, 0.1).assign(phi=0.0, dphi=0.1),
        "x_gait": _synthetic(120, 0, 0, -0.1).assign(phi=0.0, dphi=0.1),
    }
    claims = claims_table(
        dict(der=der2, model=model2, cfg=paper_cfg, sims=sims, symmetry=sym, paper_parameters={"mu": (0.3, 0.5)})
    ).set_index("claim_id")
    assert claims.loc["y_gait_net_y", "status"] == "qualitative"
    assert "paper value assumes the paper's parameters" in claims.loc["y_gait_net_y", "interpretation"]
    assert claims.loc["prop1_x_even", "status"] == "reproduced"  # holds for any parameters
