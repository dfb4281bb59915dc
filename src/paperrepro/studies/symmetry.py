"""Proposition 1 and Table 1 (Sec. 4.3, Lemma 2): which sign choices leave Eq. (16) invariant,
and the numeric residuals of the forward/reverse pair of Fig. 3.
"""

from __future__ import annotations

import itertools
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.io import SIMULATION_COLUMNS, read_csv
from paperrepro.model.robot import FIBER

if TYPE_CHECKING:  # sympy and the derivation are imported where used: plot jobs never load them
    import sympy as sp

    from paperrepro.model.derivation import UPMDerivation


def _canon_zero(expr: sp.Expr) -> bool:
    import sympy as sp
    from sympy.simplify.fu import TR8

    num, _ = sp.fraction(sp.together(sp.expand(expr)))
    return sp.expand(TR8(sp.expand(num))) == 0


def parity(expr: sp.Expr, phi, all_phi=None) -> int | None:
    """Parity of a coefficient under ``phi -> -phi``.

    Parameters
    ----------
    expr : sympy.Expr
    phi : sympy.Symbol or sequence of sympy.Symbol
        The shape angle(s) reversed together.
    all_phi : sequence of sympy.Symbol, optional
        All shape angles; if given, the exact trigonometric-polynomial route
        of :func:`paperrepro.model.parity.ratio_parity` is tried first.

    Returns
    -------
    int or None
        ``0`` if the coefficient vanishes identically, ``+1`` if even, ``-1``
        if odd, ``None`` if neither.
    """
    import sympy as sp

    from paperrepro.model.parity import ratio_parity  # sympy (~1 s): check_symmetry reads tables only

    phis = [phi] if isinstance(phi, sp.Symbol) else list(phi)
    if all_phi is not None:
        try:
            return ratio_parity(expr, list(all_phi), {list(all_phi).index(p) for p in phis})
        except ValueError:
            pass  # not a ratio of trigonometric polynomials: general route below
    if expr == 0 or _canon_zero(expr):
        return 0
    flipped = expr.subs({p: -p for p in phis}, simultaneous=True)
    if _canon_zero(flipped - expr):
        return 1
    if _canon_zero(flipped + expr):
        return -1
    return None


def _variable_sign(term: str, choice: tuple[int, int, int], reversed_inputs=("1",)) -> int:
    """Sign of the variable a coefficient multiplies, for input r and its reverse r_bar.

    ``xi_x, xi_y, omega`` follow the assumed ``choice``; ``dphi_j`` and
    ``ddphi_j`` change sign when input ``j`` is reversed (Definition 4) and
    keep it otherwise; products multiply.
    """
    sx, sy, st = choice
    factors = {"x": sx, "y": sy, "theta": st}

    def shape_sign(var: str) -> int:
        return -1 if var.lstrip("d").removeprefix("phi") in reversed_inputs else 1

    kind, _, rest = term.partition("_")
    if kind == "drift":
        return factors[rest]
    if kind == "push":
        return shape_sign(rest)
    if kind == "cross":
        sign = 1
        for v in rest.split("_"):
            sign *= factors["theta"] if v == "theta" else shape_sign(v)
        return sign
    raise ValueError(term)


def choice_label(choice) -> str:
    return "(" + ", ".join(f"{c:+d}" for c in choice) + ")"


def reversals(m: int) -> list[tuple[str, ...]]:
    """Every non-empty set of reversed inputs, as tuples of input numbers ``"1"..."m"``."""
    inputs = [str(j + 1) for j in range(m)]
    return [c for k in range(1, m + 1) for c in itertools.combinations(inputs, k)]


def reversal_label(rev: tuple[str, ...]) -> str:
    """``("1", "2")`` -> ``"phi1+phi2"``."""
    return "+".join(f"phi{j}" for j in rev)


def symmetry_table(derivation: UPMDerivation) -> pd.DataFrame:
    """Lemma 2's 2^3 sign choices checked symbolically against every term of Eq. (16).

    For each pad case, set of reversed inputs (two links: only ``phi1``),
    choice ``(s_x, s_y, s_theta)`` (``xi_k(r_bar) = s_k xi_k(r)``), equation
    and term: the coefficient's parity under reversing those inputs, the
    sign of the variable it multiplies, their product, and the sign the
    equation's left-hand side needs.  A term is consistent when the product
    equals the left-hand-side sign or the coefficient is identically zero;
    a choice is valid when every term of every equation is consistent.

    Returns
    -------
    pandas.DataFrame
        Columns ``kind, n_links, pads, reversed, choice, equation, term,
        coefficient_parity, variable_sign, product, lhs_sign, consistent,
        choice_valid, quantity, residual`` (``kind = "symbolic"``; numeric
        rows are added by :func:`prop1_residuals`).
    """
    from paperrepro.model.tables import coefficient_table, pad_cases  # sympy (~1 s): as in parity

    rows = []
    for pads in pad_cases(derivation.n_links):
        coefs = coefficient_table(derivation, pads)
        for rev in reversals(derivation.m):
            flip = [derivation.phi[int(j) - 1] for j in rev]
            par = {(c["equation"], c["term"]): parity(c["expr"], flip, derivation.phi) for c in coefs}
            for choice in itertools.product((1, -1), repeat=3):
                block = []
                for k, eq in enumerate(FIBER):
                    lhs = choice[k]
                    for c in coefs:
                        if c["equation"] != eq:
                            continue
                        p = par[(eq, c["term"])]
                        v = _variable_sign(c["term"], choice, rev)
                        prod = None if p is None else p * v
                        ok = p == 0 or prod == lhs
                        block.append(
                            {
                                "kind": "symbolic",
                                "n_links": derivation.n_links,
                                "pads": pads,
                                "reversed": reversal_label(rev),
                                "choice": choice_label(choice),
                                "equation": eq,
                                "term": c["term"],
                                "coefficient_parity": "none" if p is None else p,
                                "variable_sign": v,
                                "product": "none" if prod is None else (0 if p == 0 else prod),
                                "lhs_sign": lhs,
                                "consistent": bool(ok),
                            }
                        )
                valid = all(r["consistent"] for r in block)
                for r in block:
                    r["choice_valid"] = valid
                rows.extend(block)
    df = pd.DataFrame(rows)
    df["quantity"] = ""
    df["residual"] = np.nan
    return df


def valid_choices(sym: pd.DataFrame, pads: str = "general") -> list[str]:
    """Labels of the valid sign choices for one pad case."""
    sel = sym[(sym.kind == "symbolic") & (sym.pads == pads) & (sym.choice_valid.astype(str) == "True")]
    return sorted(sel.choice.unique())


def prop1_residuals(forward: pd.DataFrame, reverse: pd.DataFrame) -> dict[str, float]:
    """Numeric residuals of Prop. 1 (Eq. 20) from a simulation pair r, r_bar.

    Returns
    -------
    dict
        ``max|x(r) - x(r_bar)|``, ``max|y(r) + y(r_bar)|``,
        ``max|theta(r) + theta(r_bar)|`` (m, m, rad) and the scale of the motion.
    """
    if not np.allclose(forward.t, reverse.t):
        raise ValueError("forward and reverse simulations must share their time grid")
    return {
        "max|x(r) - x(r_bar)|": float(np.max(np.abs(forward.x - reverse.x))),
        "max|y(r) + y(r_bar)|": float(np.max(np.abs(forward.y + reverse.y))),
        "max|theta(r) + theta(r_bar)|": float(np.max(np.abs(forward.theta + reverse.theta))),
        "max|x(r)|": float(np.max(np.abs(forward.x))),
        "max|y(r)|": float(np.max(np.abs(forward.y))),
        "max|theta(r)|": float(np.max(np.abs(forward.theta))),
    }


def symmetry_with_residuals(sym: pd.DataFrame, residuals: dict[str, float]) -> pd.DataFrame:
    """Append Prop. 1's numeric residuals to the symbolic table (``kind = "numeric"``)."""
    num = pd.DataFrame(
        [{"kind": "numeric", "pads": "d1=d2", "quantity": k, "residual": v} for k, v in residuals.items()]
    )
    return pd.concat([sym, num], ignore_index=True)[list(sym.columns)]


def symmetry_report(table, fig3_forward, fig3_reverse) -> pd.DataFrame:
    """``symmetry.csv``: the shared symbolic Table 1 plus this run's Prop. 1 residuals (Fig. 3 pair)."""
    sym = read_csv(table)
    forward, reverse = (
        read_csv(f, columns=SIMULATION_COLUMNS, finite=SIMULATION_COLUMNS) for f in (fig3_forward, fig3_reverse)
    )
    return symmetry_with_residuals(sym, prop1_residuals(forward, reverse))
