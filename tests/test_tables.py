"""Coefficient tables of Eq. (16): pad cases (Eqs. 25, 29), substitution, table shape, caching."""

import numpy as np
import pytest
import sympy as sp

from paperrepro.model.tables import PAD_CASES, coefficient_table, identical_substitution, pad_cases, reduced_terms_table


def test_pad_cases_by_number_of_links():
    assert pad_cases(2) is PAD_CASES
    assert set(pad_cases(3)) == {"general", "d1=d2=d3", "d1=-d3,d2=0"}
    assert set(pad_cases(4)) == {"general"}


def test_unknown_pad_case(der2):
    with pytest.raises(ValueError, match=r"pads must be one of \['d1=-d2', 'd1=d2', 'general'\] for 2 links"):
        identical_substitution(der2, "d1=0")


def test_symmetric_pads_null_x_and_theta_forcing(der2):
    """Eq. 25: with d1 = -d2 the x and theta push terms and theta drift_y vanish identically."""
    rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der2, "d1=-d2")}
    for key in [("x", "push_dphi1"), ("theta", "push_dphi1"), ("theta", "drift_y"), ("x", "drift_y")]:
        assert rows[key] == 0, key
    assert rows[("y", "push_dphi1")] != 0  # the y push that makes the y-gait move


def test_rows_are_the_derivation_with_identical_links(der2):
    """Each row equals the derivation's coefficient with the links made identical (rounding only, 1e-13)."""
    sub = identical_substitution(der2, "general")
    point = {sp.Symbol(n, positive=True): v for n, v in zip(("M", "J", "L", "mu", "nu"), (1.3, 0.2, 0.9, 0.4, 1.7))}
    point |= {sp.Symbol("d1", real=True): -0.3, sp.Symbol("d2", real=True): 0.6, der2.phi[0]: 0.7}
    rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der2, "general")}
    for r, eq in enumerate(("x", "y", "theta")):
        for c, col in enumerate(("x", "y", "theta")):
            want = float(der2.drift[r, c].xreplace(sub).xreplace(point))
            assert abs(float(rows[(eq, f"drift_{col}")].xreplace(point)) - want) <= 1e-13 * max(1.0, abs(want))


def test_table_is_a_fresh_copy(der2):
    first = coefficient_table(der2, "d1=d2")
    first[0]["expr"] = sp.Integer(99)
    assert coefficient_table(der2, "d1=d2")[0]["expr"] != 99


def test_reduced_terms_table_shape(der2):
    df = reduced_terms_table([der2])
    assert list(df.columns) == ["n_links", "pads", "equation", "term", "expression"]
    assert set(df.pads) == set(PAD_CASES)
    assert len(df) == len(PAD_CASES) * 3 * 7  # per pad case: 3 equations x (3 drift + 2 push + 2 cross)
    assert np.all([sp.sympify(e) is not None for e in df.expression])  # every expression parses back


def test_expression_text_is_str(der2):
    """The memoising printer writes exactly str() of every coefficient (shared sub-terms printed once)."""
    from paperrepro.model.tables import ExpressionText

    text = ExpressionText()
    exprs = [row["expr"] for pads in pad_cases(2) for row in coefficient_table(der2, pads)]
    x = sp.Symbol("x")
    exprs += [sp.Float(2.5) * x + sp.Float(1.0), (x + 1) ** -2 / 3, -x / 2 - sp.Rational(1, 3), sp.Integer(0)]
    assert [text(e) for e in exprs] == [str(e) for e in exprs]
    assert [text(e) for e in exprs] == [str(e) for e in exprs]  # the second pass from the memo
