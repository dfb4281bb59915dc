"""The paper's printed expressions, transcribed once, compared with the derivation.

This module is the only place where formulas printed in the paper are typed
in.  Each is compared symbolically with the derived expression
(``simplify(printed - derived) == 0``).  Where they differ, a small set of
candidate corrections (swapping ``mu`` and ``nu``, ``sin`` and ``cos`` in
the denominators, the pads, an overall sign, ...) is tried and the note names
those that make them agree.

Sign and symbol conventions of the comparison are those of
:mod:`paperrepro.model.derivation`: ``d_i`` signed along link ``i``'s own unit
vector, ``mu`` along the link, ``nu`` across it, ``phi = (alpha_2 -
alpha_1)/2``, body frame at the centre of mass with first axis at ``theta``.
The left-hand side of Eq. (16) is read as the body-frame components of the
inertial acceleration (Sec. 4.2).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from sympy.simplify.fu import TR8

from paperrepro.model.derivation import J, L, M, UPMDerivation, d, d1, d2, mu, nu
from paperrepro.model.tables import ExpressionText, coefficient_table, identical_substitution
from paperrepro.model.trig import evaluate_float

if TYPE_CHECKING:  # pandas only where the table is built: derive_equations reads PRINTED (~0.3 s CPU)
    import pandas as pd

__all__ = ["PRINTED", "PrintedExpression", "erratum_table", "derived_expression"]

phi = sp.Symbol("phi1", real=True)
c, s = sp.cos(phi), sp.sin(phi)
th = sp.Symbol("theta", real=True)
xd, yd, thd, phid = sp.symbols("dx dy dtheta dphi1", real=True)


@dataclass(frozen=True)
class PrintedExpression:
    """One expression as printed.

    Attributes
    ----------
    location : str
        Where the paper prints it.
    term : str
        Our name for it (``equation:term`` of ``reduced_terms.csv`` or a name
        of :func:`derived_expression`).
    pads : str
        Pad case in force where it is printed.
    printed : sympy.Expr
        The transcription.
    note : str
        Transcription remarks (how a garbled print was read).
    """

    location: str
    term: str
    pads: str
    printed: sp.Expr
    note: str = ""


def _g(eq: str, term: str) -> str:
    return f"{eq}:{term}"


_den = 2 * J + 2 * M * L**2 * s**2
_den2 = J + L**2 * M * s**2
_S42 = "Sec. 4.2 (Eq. 22)"
_S441 = "Sec. 4.4.1"
_S452 = "Sec. 4.5.2 (A_D)"

PRINTED: list[PrintedExpression] = [
    # --- Sec. 4.1: kinetic energy and pad velocities -------------------------
    PrintedExpression(
        "Sec. 4.1",
        "kinetic_energy",
        "general",
        M * (xd**2 + yd**2) + (J + M * (L * c) ** 2) * thd**2 + (J + M * (L * s) ** 2) * phid**2,
    ),
    PrintedExpression(
        "Sec. 4.1",
        "v1_par",
        "general",
        sp.cos(th - phi) * xd + sp.sin(th - phi) * yd + L / 2 * sp.sin(2 * phi) * (thd + phid),
    ),
    PrintedExpression(
        "Sec. 4.1",
        "v2_par",
        "general",
        sp.cos(th + phi) * xd + sp.sin(th + phi) * yd + L / 2 * sp.sin(2 * phi) * (thd - phid),
    ),
    PrintedExpression(
        "Sec. 4.1",
        "v1_perp",
        "general",
        -sp.sin(th - phi) * xd + sp.cos(th - phi) * yd + (d1 - L * c**2) * thd + (-d1 + L * s**2) * phid,
        "printed 'L d_phi^2' in the last column read as 'L s_phi^2'",
    ),
    PrintedExpression(
        "Sec. 4.1",
        "v2_perp",
        "general",
        -sp.sin(th + phi) * xd + sp.cos(th + phi) * yd + (d2 + L * s**2) * thd + (d2 + L * s**2) * phid,
        "printed 'L d_phi^2' in the last column read as 'L s_phi^2'",
    ),
    # --- Sec. 4.2, Eq. 22 ------------------------------------------------------
    PrintedExpression(_S42, _g("x", "drift_x"), "general", -(nu * c**2 + mu * s**2) / M),
    PrintedExpression(_S42, _g("x", "drift_y"), "general", sp.Integer(0)),
    PrintedExpression(
        _S42, _g("x", "drift_theta"), "general", s / (2 * M) * (mu * (-d1 + d2 + 2 * L) - 2 * L * c**2 * (mu + nu))
    ),
    PrintedExpression(_S42, _g("x", "push_dphi1"), "general", mu * s / (2 * M) * (d1 + d2)),
    PrintedExpression(_S42, _g("x", "cross_dphi1_theta"), "general", sp.Integer(0)),
    PrintedExpression(
        _S42,
        _g("y", "drift_x"),
        "general",
        sp.Integer(0),
        "printed garbled as 'y gamma_x, y gamma_y = 0'; read as y gamma_x = 0",
    ),
    PrintedExpression(_S42, _g("y", "drift_y"), "general", -(mu * c**2 + nu * s**2) / M),
    PrintedExpression(_S42, _g("y", "drift_theta"), "general", -mu * c / (2 * M) * (d1 + d2)),
    PrintedExpression(
        _S42, _g("y", "push_dphi1"), "general", c / (2 * M) * (mu * (-2 * L * c**2 + d1 - d2) + 2 * L * nu * s**2)
    ),
    PrintedExpression(_S42, _g("y", "cross_dphi1_theta"), "general", sp.Integer(0)),
    PrintedExpression(_S42, _g("theta", "drift_x"), "general", s / _den * ((d2 - d1) * mu + 2 * L * (mu - nu) * s**2)),
    PrintedExpression(_S42, _g("theta", "drift_y"), "general", -mu * c / _den * (d1 + d2)),
    PrintedExpression(
        _S42,
        _g("theta", "drift_theta"),
        "general",
        -mu / (2 * _den2) * (d1**2 + d2**2) - L * s**2 / _den2 * ((mu * (d2 - d1) + L * nu) + (mu - nu) * s**2),
        "transcribed as printed, including the dimensionally odd '(mu - nu) s^2' without L",
    ),
    PrintedExpression(_S42, _g("theta", "push_dphi1"), "general", -(d1 + d2) * mu * (-d1 + d2 + L) / (2 * _den2)),
    PrintedExpression(_S42, _g("theta", "cross_dphi1_theta"), "general", 2 * L**2 * M * c * s / _den2),
    # --- Sec. 4.4.1 (conditions for the y-gait) ---------------------------------
    PrintedExpression(_S441, _g("x", "push_dphi1"), "general", mu * s / (2 * M) * (d1 + d2)),
    PrintedExpression(_S441, _g("theta", "drift_y"), "general", -mu * c / _den * (d1 + d2)),
    PrintedExpression(_S441, _g("theta", "push_dphi1"), "general", -(d1 + d2) * mu * (-d1 + d2 + L) / (2 * _den2)),
    PrintedExpression(_S441, _g("theta", "cross_dphi1_theta"), "general", 2 * L**2 * M * c * s / _den2),
    # --- Eq. 26: y equation with d = -d1 = d2 -----------------------------------
    PrintedExpression(
        "Eq. 26",
        "Gamma_d",
        "d1=-d2",
        mu / M * (c**2 + nu / mu * s**2),
        "Gamma_d = -y gamma_y (drift), from y_dd + Gamma_d y_d = Gamma_p phi_d",
    ),
    PrintedExpression(
        "Eq. 26", "Gamma_p", "d1=-d2", -mu * L * c / M * (d / L - (nu / mu - 1) * c**2), "Gamma_p = y gamma_phi1 (push)"
    ),
    # --- Sec. 4.5.2: A_D for d1 = d2 = d ----------------------------------------
    PrintedExpression(_S452, _g("x", "drift_x"), "d1=d2", ((nu - mu) * s**2 - nu) / M),
    PrintedExpression(_S452, _g("x", "drift_y"), "d1=d2", sp.Integer(0)),
    PrintedExpression(_S452, _g("x", "drift_theta"), "d1=d2", L * s * ((mu + nu) * s**2 - nu) / M),
    PrintedExpression(_S452, _g("y", "drift_x"), "d1=d2", sp.Integer(0)),
    PrintedExpression(_S452, _g("y", "drift_y"), "d1=d2", ((mu - nu) * s**2 - mu) / M),
    PrintedExpression(_S452, _g("y", "drift_theta"), "d1=d2", d * mu * c / M),
    PrintedExpression(_S452, _g("theta", "drift_x"), "d1=d2", L * (mu - nu) * s**3 / (L**2 * M * s**2 + J)),
    PrintedExpression(_S452, _g("theta", "drift_y"), "d1=d2", d * mu * c / (L**2 * M * s**2 + J)),
    PrintedExpression(
        _S452,
        _g("theta", "drift_theta"),
        "d1=d2",
        (mu * d**2 + L**2 * s**2 * (nu * c**2 + mu * s**2)) / (L**2 * M * s**2 + J),
    ),
]


def derived_expression(derivation: UPMDerivation, term: str, pads: str) -> sp.Expr:
    """The derived counterpart of a printed term, in the paper's two-link symbols.

    Parameters
    ----------
    derivation : UPMDerivation
        Two-link derivation.
    term : str
        ``"equation:coefficient"`` (a row of ``reduced_terms.csv``),
        ``kinetic_energy``, ``v{i}_par``/``v{i}_perp`` (inertial pad
        velocities in ``dx, dy, dtheta, dphi1``), ``Gamma_d`` or ``Gamma_p``.
    pads : str
        Pad case.
    """
    sub = identical_substitution(derivation, pads)
    sub[derivation.phi[0]] = phi
    if ":" in term:
        eq, coef = term.split(":")
        for row in coefficient_table(derivation, pads):
            if row["equation"] == eq and row["term"] == coef:
                return row["expr"].subs(derivation.phi[0], phi)
        raise KeyError(term)
    if term == "Gamma_d":
        return -derived_expression(derivation, "y:drift_y", pads)
    if term == "Gamma_p":
        return derived_expression(derivation, "y:push_dphi1", pads)
    xi_x, xi_y, omega = derivation.xi
    inertial = {
        xi_x: sp.cos(th) * xd + sp.sin(th) * yd,
        xi_y: -sp.sin(th) * xd + sp.cos(th) * yd,
        omega: thd,
        derivation.dphi[0]: phid,
    }
    if term == "kinetic_energy":
        expr = derivation.kinetic
    elif term.startswith("v") and term[1].isdigit():
        i = int(term[1]) - 1
        kind = term.split("_")[1]
        # body-frame projection is rotation invariant: pad velocity along e_i
        expr = derivation.pad_velocity[kind][i]
    else:
        raise KeyError(term)
    return expr.xreplace(inertial).xreplace(sub)  # symbols for expressions in neither: what subs gives, faster


def _numerically_zero(expr: sp.Expr, n: int = 3) -> bool:
    """``expr`` vanishes at ``n`` random points (a non-zero value proves it is not 0).

    Evaluated by walking the tree in double precision (:func:`~paperrepro.model.trig.evaluate_float`),
    the same points and threshold as a ``lambdify(..., "math")`` of it, without compiling one
    function per candidate correction (340 of them: 2.6 s of the erratum's 4.4 s of CPU).
    """
    syms = sorted(expr.free_symbols, key=str)
    if not syms:
        return abs(complex(expr)) < 1e-12
    rng = np.random.default_rng(12345)
    for _ in range(n):
        point = dict(zip(syms, (float(v) for v in rng.uniform(0.3, 1.3, len(syms)))))
        try:
            if abs(evaluate_float(expr, point)) > 1e-9:
                return False
        except ZeroDivisionError:
            continue
    return True


def _zero_on_the_circle(num: sp.Expr) -> bool | None:
    """Exact test of ``num == 0`` for a polynomial in sines and cosines of symbols (``phi``, ``theta``).

    Multiple and summed angles are expanded; then with ``S_x = sin(x)``, ``C_x = cos(x)`` for
    each angle ``x``, ``num`` vanishes for all angles iff its remainder modulo the
    ``S_x^2 + C_x^2 - 1`` (a Groebner basis: coprime leading terms ``C_x^2``) is the zero
    polynomial.  The remainder is linear in each ``C_x``, and ``C_x = +-sqrt(1 - S_x^2)`` for
    every ``S_x`` in (-1, 1) forces each coefficient to vanish.  ``None`` if a sine or cosine
    of anything but a symbol is left (then this test does not decide).
    """
    e = sp.expand(sp.expand_trig(num))
    trig = e.atoms(sp.sin, sp.cos)
    angles = sorted({f.args[0] for f in trig}, key=str)
    if any(not a.is_Symbol for a in angles):
        return None
    sines = {a: sp.Dummy(f"S_{a}") for a in angles}
    cosines = {a: sp.Dummy(f"C_{a}") for a in angles}
    e = e.xreplace({sp.sin(a): sines[a] for a in angles} | {sp.cos(a): cosines[a] for a in angles})
    if e.atoms(sp.sin, sp.cos) or any(e.has(a) for a in angles):
        return None  # an angle also outside a sine or cosine
    gens = [cosines[a] for a in angles] + [sines[a] for a in angles]
    if not gens:
        return sp.expand(e) == 0
    if not e.is_polynomial(*gens):
        return None  # a sine or cosine under a root, an Abs, a fractional power: not decided here
    basis = [cosines[a] ** 2 + sines[a] ** 2 - 1 for a in angles]
    _, rest = sp.reduced(e, basis, *gens, order="lex")
    return sp.expand(rest) == 0


def _is_zero(expr: sp.Expr) -> bool:
    """Test of ``expr == 0``: numeric screen, then symbolic proof.

    Sound in both directions: a non-zero value at a random point proves "not zero"; the
    numerator reduced modulo ``sin^2 + cos^2 = 1`` (:func:`_zero_on_the_circle`) decides
    exactly for the polynomials in ``sin(phi), cos(phi)`` that all of Eq. 16's terms are.
    Only a numerator with ``phi`` in another form falls back to ``TR8``/``simplify``,
    which can miss a zero.  (Before this test, ``TR8``/``simplify`` missed one: Sec. 4.2
    ``theta:drift_x`` with mu<->nu and s^2<->c^2 swapped is identically the derived term,
    ``sin(phi) + sin(3 phi) = 4 sin(phi) cos(phi)^2``, and the row said no correction explains it.)
    """
    if not _numerically_zero(expr):
        return False
    # the numerator over a common denominator of the unexpanded terms (the test expands it): expanding
    # first splits every ratio into a fraction per term, which together() then has to recombine
    exact = _zero_on_the_circle(sp.fraction(sp.together(expr))[0])
    if exact is not None:
        return exact
    num, _ = sp.fraction(sp.together(sp.expand(expr)))
    num = sp.expand(TR8(sp.expand(sp.expand_trig(num))))
    return num == 0 or sp.simplify(num) == 0


_ALT = {
    "mu and nu swapped": lambda e: e.xreplace({mu: nu, nu: mu}),
    "sin^2 and cos^2 swapped in the denominator": lambda e: _swap_den(e),
    "s^2 and c^2 swapped": lambda e: e.xreplace({s**2: c**2, c**2: s**2}),
    "overall sign flipped": lambda e: -e,
    "d1 and d2 swapped": lambda e: e.xreplace({d1: d2, d2: d1}),
    "d replaced by -d": lambda e: e.xreplace({d: -d, d1: -d1, d2: -d2}),
    "phi replaced by -phi": lambda e: e.xreplace({phi: -phi}),
}


@lru_cache(maxsize=256)
def _swap_den(e: sp.Expr) -> sp.Expr:
    """``e`` with sin and cos of phi swapped in its denominator (once per expression: ``together`` is slow)."""
    num, den = sp.fraction(sp.together(e))
    return num / den.xreplace({s: sp.Symbol("_c"), c: sp.Symbol("_s")}).xreplace(
        {sp.Symbol("_c"): c, sp.Symbol("_s"): s}
    )


def _explain(printed: sp.Expr, derived: sp.Expr) -> str:
    """Find corrections (single or pairs) of the printed form that make it agree."""
    names = list(_ALT)
    for k in names:
        if _is_zero(_ALT[k](printed) - derived):
            return f"agrees with the derivation after {k}"
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            if _is_zero(_ALT[b](_ALT[a](printed)) - derived):
                return f"agrees with the derivation after {a} and {b}"
    if derived == 0:
        return "derived term vanishes identically; printed is non-zero"
    if printed == 0:
        return "printed as 0 but the derived term is non-zero"
    return "no single candidate correction or pair of them (mu<->nu, s^2<->c^2, sin<->cos in the denominator, sign, pads, phi->-phi) explains it"


def erratum_table(derivation: UPMDerivation) -> pd.DataFrame:
    """Compare every printed expression with the derivation.

    Parameters
    ----------
    derivation : UPMDerivation
        Two-link derivation.

    Returns
    -------
    pandas.DataFrame
        Columns ``location, term, printed, derived, agrees, note``.
    """
    if derivation.n_links != 2:
        raise ValueError("the paper prints two-link expressions only; pass the n_L = 2 derivation")
    import pandas as pd  # the table's one user of pandas (see the module's imports)

    rows = []
    text = ExpressionText()
    for pe in PRINTED:
        derived = derived_expression(derivation, pe.term, pe.pads)
        agrees = _is_zero(pe.printed - derived)
        note = pe.note
        if not agrees:
            expl = _explain(pe.printed, derived)
            note = f"{note}; {expl}" if note else expl
        if pe.pads != "general":
            note = f"pads {pe.pads}" + (f"; {note}" if note else "")
        rows.append(
            {
                "location": pe.location,
                "term": pe.term,
                "printed": text(pe.printed),
                "derived": text(derived),
                "agrees": bool(agrees),
                "note": note,
            }
        )
    return pd.DataFrame(rows, columns=["location", "term", "printed", "derived", "agrees", "note"])
