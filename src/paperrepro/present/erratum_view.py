"""The erratum section: printed vs derived expressions typeset side by side, by where the paper prints them."""

from __future__ import annotations

import re

import pandas as pd
import sympy as sp
from markupsafe import Markup

from .claims_view import correction_of
from .mathml import erratum_formula, paper_form, parse, to_mathml

__all__ = ["term_label", "erratum_context"]

_VAR = {"x": "x", "y": "y", "theta": "θ", "dphi1": "φ₁", "phi1": "φ₁"}


def term_label(term: str) -> Markup:
    """The paper's name of an erratum term: ``y:drift_theta`` -> y-gamma-theta as in Eq. (22)."""
    m = re.fullmatch(r"(x|y|theta):(drift|push|cross)_(\w+)", term)
    if m:
        eq, kind, var = m.groups()
        sub = {"drift": _VAR.get(var, var), "push": "φ₁", "cross": "φ₁θ"}[kind]
        return Markup(f"<sub>{_VAR[eq]}</sub>γ<sub>{sub}</sub> <span class='small'>({kind})</span>")
    m = re.fullmatch(r"v(\d)_(par|perp)", term)
    if m:
        return Markup(f"v<sub>{m.group(1)}</sub><sup>{'∥' if m.group(2) == 'par' else '⊥'}</sup>")
    named = {
        "kinetic_energy": "kinetic energy 𝓛(q, q̇)",
        "Gamma_d": "Γ<sub>d</sub> (drift)",
        "Gamma_p": "Γ<sub>p</sub> (push)",
    }
    return Markup(named.get(term, term))


def _row(i: int, r) -> dict:
    agrees = str(r.agrees) == "True"
    if agrees:
        p = sp.factor_terms(parse(r.printed))
        printed, derived, differs = to_mathml(p), to_mathml(paper_form(parse(r.derived), like=p)), False
    else:
        f = erratum_formula(r.printed, r.derived)
        printed, derived, differs = f.printed, f.derived, f.differs
    note = "" if pd.isna(r.note) else str(r.note)
    return {
        "i": i,
        "term": term_label(r.term),
        "printed": Markup(printed),
        "derived": Markup(derived),
        "agrees": agrees,
        "marked": differs,
        "note": note,
        "fix": "" if agrees else correction_of(note),
    }


def erratum_context(err: pd.DataFrame) -> dict:
    """Erratum rows grouped by location (paper order), typeset; counts of agreeing expressions."""
    rows = [(r.location, _row(i, r)) for i, r in enumerate(err.itertuples(index=False))]
    groups = []
    for loc in dict.fromkeys(err.location):
        items = [x for lo, x in rows if lo == loc]
        groups.append({"location": loc, "rows": items, "n": len(items), "n_ok": sum(x["agrees"] for x in items)})
    n_ok = sum(x["agrees"] for _, x in rows)
    return {"groups": groups, "n": len(rows), "n_ok": n_ok}
