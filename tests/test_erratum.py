"""Erratum table: printed expressions against the derivation."""

import sympy as sp

from paperrepro.model import erratum
from paperrepro.model.derivation import M, mu, nu
from paperrepro.model.erratum import PRINTED, PrintedExpression, erratum_table


def test_table_covers_every_printed_location(der2):
    df = erratum_table(der2)
    assert list(df.columns) == ["location", "term", "printed", "derived", "agrees", "note"]
    assert len(df) == len(PRINTED)
    locs = set(df.location)
    for loc in ("Sec. 4.2 (Eq. 22)", "Sec. 4.4.1", "Eq. 26", "Sec. 4.5.2 (A_D)"):
        assert loc in locs
    # every disagreement carries a note
    assert (df.loc[~df.agrees, "note"].str.len() > 0).all()


def test_known_agreement_and_detection(der2, monkeypatch):
    phi = erratum.phi
    correct = erratum.derived_expression(der2, "x:drift_x", "general")
    swapped = correct.xreplace({mu: nu, nu: mu})
    wrong = correct + sp.sin(phi) / M
    fake = [
        PrintedExpression("test", "x:drift_x", "general", correct),
        PrintedExpression("test", "x:drift_x", "general", swapped),
        PrintedExpression("test", "x:drift_x", "general", wrong),
    ]
    monkeypatch.setattr(erratum, "PRINTED", fake)
    df = erratum_table(der2)
    assert df.agrees.tolist() == [True, False, False]
    assert "mu and nu swapped" in df.note.iloc[1]
    assert "no single candidate correction" in df.note.iloc[2]


def test_zero_test_is_exact():
    s = sp.sin(erratum.phi)
    c = sp.cos(erratum.phi)
    assert erratum._is_zero(s**2 + c**2 - 1)
    assert not erratum._is_zero(s**2 - c**2)
    assert not erratum._is_zero(sp.Integer(0) + 1e-6 * s)
