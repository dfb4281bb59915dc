"""Coefficient tables of Eq. (16) for identical links and the paper's pad cases (Eqs. 25, 29)."""

from __future__ import annotations

import sympy as sp
from sympy.printing.str import StrPrinter

from paperrepro.model.derivation import FIBER, J, L, M, UPMDerivation, d, mu, nu
from paperrepro.model.normal_forms import simplify_ratio

PAD_CASES = {
    "general": {},
    "d1=-d2": {"d1": -d, "d2": d},
    "d1=d2": {"d1": d, "d2": d},
}


# Three identical links: identical pads, and the front-back mirror-symmetric pads
# (link 1 the mirror image of link 3, middle pad at the centre; see paperrepro.studies.three_link).
PAD_CASES_3 = {
    "general": {},
    "d1=d2=d3": {"d1": d, "d2": d, "d3": d},
    "d1=-d3,d2=0": {"d1": -d, "d2": sp.Integer(0), "d3": d},
}


def pad_cases(n_links: int) -> dict:
    """Named pad cases tabulated for ``n_links`` links (two: Eqs. 25 and 29)."""
    if n_links == 2:
        return PAD_CASES
    if n_links == 3:
        return PAD_CASES_3
    return {"general": {}}


def identical_substitution(derivation: UPMDerivation, pads: str = "general") -> dict:
    """Substitution dict making all links identical (M, J, L, mu, nu) with pads.

    Parameters
    ----------
    derivation : UPMDerivation
        A derivation (any n_L).
    pads : str
        A key of :func:`pad_cases`.  Two links: general ``d_i``, symmetric
        about the joint (Eq. 25) with ``d = -d1 = d2`` (Eq. 26), or identical
        links with ``d = d1 = d2`` (Eq. 29).  Three links: see
        :data:`PAD_CASES_3`.

    Returns
    -------
    dict
        Mapping from per-link symbols to the paper's symbols.
    """
    cases = pad_cases(derivation.n_links)
    if pads not in cases:
        raise ValueError(f"pads must be one of {sorted(cases)} for {derivation.n_links} links, got {pads!r}")
    P = derivation.params
    sub = {}
    for key, sym in (("M", M), ("J", J), ("L", L), ("mu", mu), ("nu", nu)):
        for s in P[key]:
            sub[s] = sym
    case = cases[pads]
    for i, s in enumerate(P["d"]):
        name = f"d{i + 1}"
        sub[s] = case.get(name, sp.Symbol(name, real=True))
    return sub


def _cross_order(name: str) -> tuple:
    """Order factors of a cross term as in the paper: ``dphi`` first, ``theta`` last."""
    return (name == "omega", name)


def coefficient_table(derivation: UPMDerivation, pads: str = "general") -> list[dict]:
    """Drift, push and cross coefficients of Eq. (16) as rows.

    Parameters
    ----------
    derivation : UPMDerivation
        The derivation.
    pads : str
        Pad case of :func:`pad_cases`.

    Returns
    -------
    list of dict
        Keys ``equation, term, expr`` (sympy expression, identical links).
        Computed once per derivation object and pad case (a fresh list each call).
    """
    key = (id(derivation), pads)
    hit = _COEFFICIENT_TABLES.get(key)
    if hit is None or hit[0] is not derivation:
        hit = (derivation, _coefficient_rows(derivation, pads))
        _COEFFICIENT_TABLES[key] = hit
    return [dict(row) for row in hit[1]]


_COEFFICIENT_TABLES: dict = {}


def _coefficient_rows(derivation: UPMDerivation, pads: str) -> list[dict]:
    sub = identical_substitution(derivation, pads)
    m = derivation.m
    cols = ["x", "y", "theta"]
    rows = []
    for r, eq in enumerate(FIBER):
        for c in range(3):
            rows.append({"equation": eq, "term": f"drift_{cols[c]}", "expr": derivation.drift[r, c]})
        for j in range(m):
            rows.append({"equation": eq, "term": f"push_dphi{j + 1}", "expr": derivation.push[r, j]})
            rows.append({"equation": eq, "term": f"push_ddphi{j + 1}", "expr": derivation.push[r, m + j]})
        names = [("omega", f"dphi{j + 1}") for j in range(m)]
        names += [(f"dphi{i + 1}", f"dphi{j + 1}") for i in range(m) for j in range(i, m)]
        for a, b in names:
            key = (r, *sorted((a, b)))
            expr = derivation.cross.get(key, sp.Integer(0))
            label = "cross_" + "_".join("theta" if v == "omega" else v for v in sorted((a, b), key=_cross_order))
            rows.append({"equation": eq, "term": label, "expr": expr})
    for row in rows:
        row["expr"] = simplify_ratio(row["expr"].xreplace(sub))
    return rows


def reduced_terms_table(ders: list[UPMDerivation]):
    """Rows of ``reduced_terms.csv`` for every derivation and pad case.

    Parameters
    ----------
    ders : list of UPMDerivation

    Returns
    -------
    pandas.DataFrame
        Columns ``n_links, pads, equation, term, expression``.
    """
    import pandas as pd

    out = []
    text = ExpressionText()  # str of each distinct expression and sub-expression once
    for derivation in ders:
        for pads in pad_cases(derivation.n_links):
            for row in coefficient_table(derivation, pads):
                out.append(
                    {
                        "n_links": derivation.n_links,
                        "pads": pads,
                        "equation": row["equation"],
                        "term": row["term"],
                        "expression": text(row["expr"]),
                    }
                )
    return pd.DataFrame(out, columns=["n_links", "pads", "equation", "term", "expression"])


class ExpressionText(StrPrinter):
    """``str(expr)`` for many expressions, each distinct sub-expression printed once.

    sympy's ``str`` is ``StrPrinter({"order": None}).doprint``; a node's text does not depend on
    where it sits (the parent only adds parentheses), except a Float's (trailing zeros depend on the
    nesting level), so expressions with a Float are printed by ``str`` itself.  The tables print
    hundreds of terms that recur across equations and pad cases (sorting a sum's terms for printing
    is most of the cost).
    """

    def __init__(self):
        super().__init__({"order": None})
        self._memo: dict = {}

    def __call__(self, expr: sp.Expr) -> str:
        if not isinstance(expr, sp.Basic) or expr.atoms(sp.Float):
            return str(expr)
        return self.doprint(expr)

    def _print(self, expr, **kwargs) -> str:
        if kwargs or not isinstance(expr, sp.Basic):
            return super()._print(expr, **kwargs)
        hit = self._memo.get(expr)
        if hit is None:
            hit = self._memo[expr] = super()._print(expr)
        return hit
