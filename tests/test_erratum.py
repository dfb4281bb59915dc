"""Erratum table: every printed expression's verdict and explanation pinned, with the paper's reason.

A change in the zero test, a transcription or the derivation that flips a row fails here instead of
silently changing the report. ``den`` below is the denominator ``J + M L^2 (.)^2`` of the theta row:
the derived one is ``J + M L^2 cos^2(phi)``, the moment of inertia of the kinetic energy printed in
Sec. 4.1 (its theta_dot^2 coefficient), the printed one has sin^2.
"""

import pytest
import sympy as sp

from paperrepro.model import erratum
from paperrepro.model.derivation import M, mu, nu
from paperrepro.model.erratum import PRINTED, PrintedExpression, erratum_table

MU_NU = "mu and nu swapped"
DEN = "sin^2 and cos^2 swapped in the denominator"
S2C2 = "s^2 and c^2 swapped"

# (location, term, agrees, explanation category, reason from the paper's printed expression)
EXPECTED = [
    (
        "Sec. 4.1",
        "kinetic_energy",
        True,
        "agrees",
        "T = M(x'^2+y'^2) + (J+M L^2 c^2) theta'^2 + (J+M L^2 s^2) phi'^2 as printed",
    ),
    ("Sec. 4.1", "v1_par", True, "agrees", "v1 along link 1, printed with L/2 sin(2 phi)(theta' + phi')"),
    ("Sec. 4.1", "v2_par", True, "agrees", "v2 along link 2, printed with L/2 sin(2 phi)(theta' - phi')"),
    ("Sec. 4.1", "v1_perp", True, "agrees", "agrees once the garbled 'L d_phi^2' is read as 'L s_phi^2'"),
    (
        "Sec. 4.1",
        "v2_perp",
        False,
        "unexplained",
        "the theta' coefficient is printed d2 + L s^2; link 2 needs d2 + L c^2 like link 1 (one entry, not a whole-expression swap)",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "x:drift_x",
        False,
        MU_NU,
        "printed -(nu c^2 + mu s^2)/M: at phi = 0 sliding along x is along both links, so only mu acts (Eqs. 3-5)",
    ),
    ("Sec. 4.2 (Eq. 22)", "x:drift_y", True, "agrees", "printed 0: translation drift is diagonal in the body frame"),
    (
        "Sec. 4.2 (Eq. 22)",
        "x:drift_theta",
        False,
        "unexplained",
        "the pad part mu(d2 - d1) is nu(d2 - d1) in the derivation but the L part is not the swapped one",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "x:push_dphi1",
        False,
        MU_NU,
        "printed mu s (d1 + d2)/(2M): the pads' sideways push, which nu resists",
    ),
    ("Sec. 4.2 (Eq. 22)", "x:cross_dphi1_theta", True, "agrees", "printed 0: the translation rows have no cross term"),
    ("Sec. 4.2 (Eq. 22)", "y:drift_x", True, "agrees", "garbled 'y gamma_x, y gamma_y = 0' read as y gamma_x = 0"),
    (
        "Sec. 4.2 (Eq. 22)",
        "y:drift_y",
        False,
        MU_NU,
        "printed -(mu c^2 + nu s^2)/M: at phi = 0 sliding along y is across both links, so only nu acts",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "y:drift_theta",
        False,
        MU_NU,
        "printed -mu c (d1 + d2)/(2M): turning moves the pads across their links",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "y:push_dphi1",
        False,
        "unexplained",
        "pad part mu(d1 - d2) is nu(d1 - d2) in the derivation, L part not swapped: no single correction",
    ),
    ("Sec. 4.2 (Eq. 22)", "y:cross_dphi1_theta", True, "agrees", "printed 0"),
    (
        "Sec. 4.2 (Eq. 22)",
        "theta:drift_x",
        False,
        f"{MU_NU} and {S2C2}",
        "printed (2L(mu - nu)s^2 + mu(d2 - d1)) s/(2J + 2ML^2 s^2); the derivation's L part is "
        "L(nu - mu)(sin phi + sin 3phi)/4 = L(nu - mu) s c^2: mu<->nu and s^2<->c^2 everywhere",
    ),
    ("Sec. 4.2 (Eq. 22)", "theta:drift_y", False, f"{MU_NU} and {DEN}", "printed -mu c (d1 + d2)/(2J + 2M L^2 s^2)"),
    (
        "Sec. 4.2 (Eq. 22)",
        "theta:drift_theta",
        False,
        "unexplained",
        "printed with a dimensionally odd (mu - nu) s^2 without L: cannot equal any derived term",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "theta:push_dphi1",
        False,
        f"{MU_NU} and {DEN}",
        "printed -(d1 + d2) mu (d2 - d1 + L)/(2(J + M L^2 s^2))",
    ),
    (
        "Sec. 4.2 (Eq. 22)",
        "theta:cross_dphi1_theta",
        False,
        DEN,
        "printed 2 L^2 M c s/(J + M L^2 s^2): the numerator is d/dphi of the printed inertia J + M L^2 c^2 (Sec. 4.1)",
    ),
    ("Sec. 4.4.1", "x:push_dphi1", False, MU_NU, "repeats the Sec. 4.2 term"),
    ("Sec. 4.4.1", "theta:drift_y", False, f"{MU_NU} and {DEN}", "repeats the Sec. 4.2 term"),
    ("Sec. 4.4.1", "theta:push_dphi1", False, f"{MU_NU} and {DEN}", "repeats the Sec. 4.2 term"),
    ("Sec. 4.4.1", "theta:cross_dphi1_theta", False, DEN, "repeats the Sec. 4.2 term"),
    ("Eq. 26", "Gamma_d", False, MU_NU, "Gamma_d = mu/M (c^2 + nu/mu s^2) is -y gamma_y of Sec. 4.2, same swap"),
    ("Eq. 26", "Gamma_p", False, f"{MU_NU} and s^2 and c^2 swapped", "Gamma_p = -mu L c/M (d/L - (nu/mu - 1) c^2)"),
    (
        "Sec. 4.5.2 (A_D)",
        "x:drift_x",
        False,
        MU_NU,
        "((nu - mu) s^2 - nu)/M is Sec. 4.2's x gamma_x with d1 = d2, same swap",
    ),
    ("Sec. 4.5.2 (A_D)", "x:drift_y", True, "agrees", "printed 0"),
    (
        "Sec. 4.5.2 (A_D)",
        "x:drift_theta",
        False,
        "unexplained",
        "L s ((mu + nu) s^2 - nu)/M: not the derived L (nu - mu) s c^2/M under any one or two corrections",
    ),
    ("Sec. 4.5.2 (A_D)", "y:drift_x", True, "agrees", "printed 0"),
    ("Sec. 4.5.2 (A_D)", "y:drift_y", False, MU_NU, "((mu - nu) s^2 - mu)/M is Sec. 4.2's y gamma_y, same swap"),
    (
        "Sec. 4.5.2 (A_D)",
        "y:drift_theta",
        False,
        f"{MU_NU} and overall sign flipped",
        "printed d mu c/M; Sec. 4.2's term with d1 = d2 = d is -mu c d/M, so the sign differs between the paper's own sections",
    ),
    (
        "Sec. 4.5.2 (A_D)",
        "theta:drift_x",
        False,
        "unexplained",
        "L (mu - nu) s^3/(J + M L^2 s^2): power of s and denominator both differ",
    ),
    (
        "Sec. 4.5.2 (A_D)",
        "theta:drift_y",
        False,
        "unexplained",
        "d mu c/(J + M L^2 s^2): needs three corrections (mu <-> nu, sign, den); pairs only are tried",
    ),
    (
        "Sec. 4.5.2 (A_D)",
        "theta:drift_theta",
        False,
        "unexplained",
        "printed positive, a drift that would grow theta_dot: the derived term is negative (dissipation)",
    ),
]


def category(row) -> str:
    """The explanation category of one erratum row, read from its note."""
    if row.agrees:
        return "agrees"
    marker = "agrees with the derivation after "
    if marker in row.note:
        return row.note.split(marker, 1)[1]
    if "no single candidate correction" in row.note:
        return "unexplained"
    raise AssertionError(f"disagreement without an explanation: {row.note!r}")


@pytest.fixture(scope="module")
def table(der2):
    return erratum_table(der2)


def test_every_printed_expression_is_pinned(table):
    assert list(table.columns) == ["location", "term", "printed", "derived", "agrees", "note"]
    assert [(r.location, r.term) for r in table.itertuples()] == [(e[0], e[1]) for e in EXPECTED]
    assert len(PRINTED) == len(EXPECTED)


@pytest.mark.parametrize("index", range(len(EXPECTED)), ids=[f"{e[0]}:{e[1]}" for e in EXPECTED])
def test_verdict_and_explanation(table, index):
    location, term, agrees, expected, reason = EXPECTED[index]
    row = next(table.iloc[[index]].itertuples())
    assert (row.location, row.term) == (location, term)
    assert row.agrees is agrees, reason
    assert category(row) == expected, reason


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
    assert [category(r) for r in df.itertuples()] == ["agrees", MU_NU, "unexplained"]


def test_zero_test_is_exact():
    s = sp.sin(erratum.phi)
    c = sp.cos(erratum.phi)
    assert erratum._is_zero(s**2 + c**2 - 1)
    assert not erratum._is_zero(s**2 - c**2)
    assert not erratum._is_zero(sp.Integer(0) + 1e-6 * s)


@pytest.mark.e2e
def test_pipeline_erratum_file_has_the_pinned_verdicts(tiny_project):
    """The erratum table the pipeline writes carries the verdicts pinned above, in order."""
    import pandas as pd

    df = pd.read_csv(tiny_project / "results" / "tiny" / "derive" / "erratum.csv")
    assert [(r.location, r.term, bool(r.agrees)) for r in df.itertuples()] == [e[:3] for e in EXPECTED]
    assert [category(r) for r in df.fillna({"note": ""}).itertuples()] == [e[3] for e in EXPECTED]


def test_exact_zero_test_sees_trigonometric_identities():
    """sin(x) + sin(3x) - 4 sin(x) cos(x)^2 is 0 (TR8 and simplify did not prove it in an erratum row)."""
    from paperrepro.model.erratum import _zero_on_the_circle

    x, t, a = erratum.phi, sp.Symbol("theta", real=True), sp.Symbol("a")
    assert _zero_on_the_circle(a * (sp.sin(x) + sp.sin(3 * x) - 4 * sp.sin(x) * sp.cos(x) ** 2)) is True
    assert _zero_on_the_circle(sp.sin(x + t) - sp.sin(x) * sp.cos(t) - sp.cos(x) * sp.sin(t)) is True
    # and it can fail: off by a term that vanishes only at some angles
    assert _zero_on_the_circle(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1 + a * sp.sin(x) ** 3) is False
    # an angle outside its sine or cosine, or a cosine under a root: undecided, left to the fallback
    assert _zero_on_the_circle(x * sp.sin(x)) is None
    assert _zero_on_the_circle(sp.sqrt(1 - sp.sin(x) ** 2) - sp.cos(x)) is None
    assert _zero_on_the_circle(sp.Abs(sp.cos(x)) - sp.cos(x)) is None
