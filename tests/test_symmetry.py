"""Table 1 logic (Lemma 2's sign choices) and Prop. 1's numeric residuals."""

import numpy as np
import pandas as pd
import pytest

from paperrepro.studies.symmetry import prop1_residuals, symmetry_table, valid_choices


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


def test_prop1_residuals():
    t = np.linspace(0, 1, 101)
    df = pd.DataFrame({"t": t, "x": t**2, "y": np.sin(t), "theta": 0.2 * t})
    rev = df.assign(y=-df.y, theta=-df.theta)
    res = prop1_residuals(df, rev)
    assert res["max|x(r) - x(r_bar)|"] == 0 and res["max|y(r) + y(r_bar)|"] == 0
    assert prop1_residuals(df.assign(y=df.y + 1e-3), rev)["max|y(r) + y(r_bar)|"] == pytest.approx(1e-3)
    with pytest.raises(ValueError, match="share their time grid"):
        prop1_residuals(df, rev.assign(t=rev.t + 1))
